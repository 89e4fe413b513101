/* A shared object built without the pic18sim pass: the loader must refuse it. */
int not_firmware(void) { return 42; }
