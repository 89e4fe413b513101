pic18_add_firmware(demo SOURCES demo/demo.c)
