# The slave firmware's timing regressions on the slave rig (boards/).
slave_firmware(slave_nominal)
# The fall zone's step shortened (PIC2.c PWM_STEP_TCY; nominal 56).
set(slave_step_variants)
foreach(step 48 40 32 28 24 20)
  slave_firmware(slave_step${step} DEFINES PWM_STEP_TCY=${step})
  list(APPEND slave_step_variants slave_step${step})
endforeach()
# The servo selected in the Timer0 handler only ADC_SETTLE_TCY before GO
# (nominal: by the previous conversion's ADC interrupt, ~180 us before).
set(slave_settle_variants)
foreach(settle 10 20 40 200)
  slave_firmware(slave_settle${settle} DEFINES ADC_SETTLE_TCY=${settle})
  list(APPEND slave_settle_variants slave_settle${settle})
endforeach()
# The main loop given CONTROL_EXTRA_US of nops on top of its work (Slave.c).
slave_firmware(slave_extra15000 DEFINES CONTROL_EXTRA_US=15000)
slave_firmware(slave_extra20000 DEFINES CONTROL_EXTRA_US=20000)
# The same 20 ms only in passes of the balance controller (Slave.c).
slave_firmware(slave_balance20000 DEFINES BALANCE_EXTRA_US=20000)
# Timer0, Timer1 and ADRES byte by byte, as the SDCC build does (PIC2.c F22).
slave_firmware(slave_sfr16_bytes DEFINES SFR16_BYTES)
# Fosc 20 MHz, 5 MIPS (PIC2.h _XTAL_FREQ; F23): every timer constant and the
# CAN bit timing derived from it.
slave_firmware(slave_20mhz DEFINES _XTAL_FREQ=20000000UL)

set(slave_test_sources test_pwm.cpp test_fall_zone.cpp test_sensing.cpp test_deadline.cpp test_can.cpp test_can_faults.cpp
  test_sfr16_bytes.cpp test_clock_20mhz.cpp)
add_executable(test_slave ${slave_test_sources})
target_link_libraries(test_slave PRIVATE pic18boards GTest::gtest_main)
target_compile_definitions(test_slave PRIVATE FIRMWARE_DIR="${CMAKE_CURRENT_BINARY_DIR}")
target_compile_options(test_slave PRIVATE -Wall -Wextra)
add_dependencies(test_slave slave_nominal ${slave_step_variants} ${slave_settle_variants}
  slave_extra15000 slave_extra20000 slave_balance20000 slave_sfr16_bytes slave_20mhz)
# Two labels per test: names from gtest_add_tests, as tests/fil does.
gtest_add_tests(TARGET test_slave SOURCES ${slave_test_sources} TEST_LIST slave_found)
set_tests_properties(${slave_found} PROPERTIES LABELS "fil;timing")

# The slave program for the real part, built by SDCC (pic18-cc --hex, the
# nominal build's sources and include directories): program memory and RAM
# within the PIC18F258's 32768 and 1536 bytes, the .hex well formed, the
# .cod and .map beside it.  Fails, never skips, without SDCC
# (scripts/build-sdcc).
set(slave_hex_include_args)
foreach(dir IN LISTS SLAVE_FIRMWARE_INCLUDE_DIRS)
  list(APPEND slave_hex_include_args -I ${dir})
endforeach()
add_test(NAME slave_hex_fits_the_part
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_hex_build.py
    ${PIC18_CC} ${CMAKE_CURRENT_BINARY_DIR}/hex/slave.hex ${slave_hex_include_args} ${SLAVE_FIRMWARE_SOURCES})
set_tests_properties(slave_hex_fits_the_part PROPERTIES LABELS unit TIMEOUT 300)
