/* A shared object built without the pic18sim pass: the loader must refuse it
 * from the file alone, before its constructor could run (the constructor
 * would add a second line to stderr, which the test rejects).  No headers:
 * the file is also compiled for another architecture. */
long write(int fd, const void *buf, unsigned long n);

__attribute__((constructor)) static void announce(void) { write(2, "foreign constructor ran\n", 24); }

int not_firmware(void) { return 42; }
