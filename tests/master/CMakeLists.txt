# The master firmware (firmware/master) in the loop: the PC on its serial
# line, slave units (target `slave`) on its CAN bus.

# The ISR made ISR_EXTRA_TCY slower at the end of every pass (PIC.c): more
# than two byte times, so three bytes back to back overrun the RX FIFO.
pic18_add_firmware(master_isr_extra3000 SOURCES ${MASTER_FIRMWARE_SOURCES}
  INCLUDE_DIRS ${MASTER_FIRMWARE_INCLUDE_DIRS} DEFINES ISR_EXTRA_TCY=3000)

set(master_test_sources test_commands.cpp test_errors.cpp test_timing.cpp)
add_executable(test_master master_bench.cpp ${master_test_sources})
target_link_libraries(test_master PRIVATE pic18boards GTest::gtest_main)
target_compile_definitions(test_master PRIVATE
  MASTER_FIRMWARE="${PROJECT_BINARY_DIR}/firmware/master.so"
  SLAVE_FIRMWARE="${PROJECT_BINARY_DIR}/firmware/slave.so"
  PLANT_DIR="${PROJECT_SOURCE_DIR}/plant"
  FIRMWARE_DIR="${CMAKE_CURRENT_BINARY_DIR}")
target_compile_options(test_master PRIVATE -Wall -Wextra)
add_dependencies(test_master master slave master_isr_extra3000)
# Two labels per test: names from gtest_add_tests, as tests/slave does.
gtest_add_tests(TARGET test_master SOURCES ${master_test_sources} TEST_LIST master_found)
set_tests_properties(${master_found} PROPERTIES LABELS "fil;timing" TIMEOUT 300)

# The master program for the real part, built by SDCC (pic18-cc --hex):
# within the PIC18F258's 32768 bytes of program memory and 1536 of RAM, the
# .hex well formed with Master.c's configuration words, .cod and .map
# beside it (tests/slave/check_hex_build.py).  Fails, never skips, without
# SDCC.
set(master_hex_include_args)
foreach(dir IN LISTS MASTER_FIRMWARE_INCLUDE_DIRS)
  list(APPEND master_hex_include_args -I ${dir})
endforeach()
add_test(NAME master_hex_fits_the_part
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/slave/check_hex_build.py
    ${PIC18_CC} ${CMAKE_CURRENT_BINARY_DIR}/hex/master.hex ${master_hex_include_args} ${MASTER_FIRMWARE_SOURCES})
set_tests_properties(master_hex_fits_the_part PROPERTIES LABELS unit TIMEOUT 300)
