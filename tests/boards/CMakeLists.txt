# The slave rig and the master stand-in (boards/), with small test firmwares.
set(boards_fw_includes ${PROJECT_SOURCE_DIR}/firmware/common ${PROJECT_SOURCE_DIR}/tests/fil/fw)
pic18_add_firmware(boards_rig_wiring SOURCES fw/rig_wiring.c INCLUDE_DIRS ${boards_fw_includes})
pic18_add_firmware(boards_can_answer SOURCES fw/can_answer.c INCLUDE_DIRS ${boards_fw_includes})
pic18_add_firmware(boards_pwm3 SOURCES fw/pwm3.c INCLUDE_DIRS ${boards_fw_includes})

add_executable(test_boards test_master_standin.cpp test_slave_rig.cpp)
target_link_libraries(test_boards PRIVATE pic18boards GTest::gtest_main)
target_compile_definitions(test_boards PRIVATE FIRMWARE_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  PLANT_DIR="${PROJECT_SOURCE_DIR}/plant")
add_dependencies(test_boards boards_rig_wiring boards_can_answer boards_pwm3)
# Several units of the slave firmware on one bus (target `slave`, firmware/slave).
target_compile_definitions(test_boards PRIVATE SLAVE_FIRMWARE="${PROJECT_BINARY_DIR}/firmware/slave.so")
add_dependencies(test_boards slave)
gtest_discover_tests(test_boards PROPERTIES LABELS unit)

# libpng (libpng-dev) reads the scope's PNGs back.
find_package(PNG REQUIRED)
add_executable(test_scope test_scope.cpp)
target_link_libraries(test_scope PRIVATE scopelib PNG::PNG GTest::gtest_main)
target_compile_definitions(test_scope PRIVATE FIRMWARE_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(test_scope boards_pwm3)
gtest_discover_tests(test_scope PROPERTIES LABELS unit)

# apps/scope end to end (scope_check.py; errors through tests/cli/cli_check.py).
set(scope $<TARGET_FILE:scope>)
set(scope_check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scope_check.py)
set(scope_error ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/cli/cli_check.py error ${scope})
set(pwm3 ${CMAKE_CURRENT_BINARY_DIR}/boards_pwm3.so)
function(scope_test name)
  add_test(NAME cli_scope_${name} COMMAND ${ARGN})
  set_tests_properties(cli_scope_${name} PROPERTIES LABELS cli)
endfunction()
scope_test(help ${scope_check} help ${scope})
scope_test(help_matches_doc ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/cli/cli_check.py help ${scope}
           ${PROJECT_SOURCE_DIR}/docs/scope.md)
scope_test(table ${scope_check} table ${scope} ${pwm3} 200016)
scope_test(png ${scope_check} png ${scope} ${pwm3})
scope_test(vcd ${scope_check} vcd ${scope} ${pwm3})
scope_test(deterministic ${scope_check} deterministic ${scope} ${pwm3})
set_tests_properties(cli_scope_deterministic PROPERTIES LABELS "cli;determinism")
scope_test(unknown_option ${scope_error} 2 "^scope: unknown option '--frobnicate'" --frobnicate)
scope_test(bad_seconds ${scope_error} 2 "--seconds wants a number of seconds > 0" --seconds -1)
scope_test(bad_pace ${scope_error} 2 "--pace wants a number >= 0 .*, not 'fast'" --pace fast)
scope_test(unknown_board ${scope_error} 2 "unknown board 'master' .boards: slave, slave-silent, robot." --board master)
scope_test(unknown_signal ${scope_error} 2 "unknown signal 'RD0' in --trace" --trace RC0,RD0)
scope_test(unwritable_vcd ${scope_error} 2 "cannot write /nonexistent/s.vcd"
           --firmware ${pwm3} --vcd /nonexistent/s.vcd)
scope_test(unwritable_png ${scope_error} 2 "cannot write /nonexistent/s.png"
           --firmware ${pwm3} --png /nonexistent/s.png)
# Opened, but full when the picture is written after the run: the file and the cause.
scope_test(full_png ${scope_error} 1 "^scope: cannot write /dev/full: No space left on device$"
           --board slave-silent --firmware ${pwm3} --seconds 0.01 --png /dev/full)
scope_test(missing_firmware ${scope_error} 1 "nope.so: cannot open" --firmware ${CMAKE_CURRENT_BINARY_DIR}/nope.so)
scope_test(bad_scu ${scope_error} 2 "--scu wants an SCU id 0..7, not '9'" --scu 9)
scope_test(robot_scu ${scope_error} 2 "--scu is for the one-unit boards. board robot has SCU ids 0..7"
           --board robot --scu 3)
# Signals of a multi-unit board carry their unit's prefix; one-unit boards take plain names.
scope_test(robot_plain_signal ${scope_error} 2 "signal 'RC0' needs a unit prefix on board robot .u0.RC0 .. u7.RC0."
           --board robot --trace u0.RC1,RC0)
scope_test(robot_bad_unit ${scope_error} 2 "signal 'u8.RC0': board robot has units u0..u7" --trace u8.RC0 --board robot)
scope_test(robot_unknown_signal ${scope_error} 2 "unknown signal 'u3.RD0' in --trace" --board robot --trace u3.RD0)
scope_test(robot_twice ${scope_error} 2 "signal 'u3.RC0' is named twice" --board robot --trace u3.RC0,u3.RC0)
scope_test(slave_prefixed_signal ${scope_error} 2 "signal 'u0.RC0': board slave has one unit, name its signals plainly"
           --trace u0.RC0)
# The window --from/--to.
scope_test(window ${scope_check} window ${scope} ${pwm3})
scope_test(window_empty ${scope_error} 2 "--from 0.5 is not before --to 0.5" --seconds 1 --from 0.5 --to 0.5)
scope_test(window_past_end ${scope_error} 2 "--to 2 is past the run's end .--seconds 1." --to 2 --seconds 1)
scope_test(window_from_past_end ${scope_error} 2 "--from 2 is not before --to 1" --from 2 --seconds 1)
scope_test(window_negative ${scope_error} 2 "--from wants a number of seconds >= 0 and at most 3600, not '-1'"
           --from -1)
scope_test(window_bad_number ${scope_error} 2 "--to wants a number of seconds >= 0 and at most 3600, not '1s'" --to 1s)
# The slave firmware (target `slave`, firmware/slave) on the default board.
if(TARGET slave)
  scope_test(slave_default_board ${scope_check} slave ${scope})
  scope_test(robot ${scope_check} robot ${scope})
  # Seven more units on the bus move none of unit 0's edges, through calibration into the move.
  scope_test(robot_unit0 ${scope_check} robot-unit0 ${scope} 3.2)
  # Through calibration into the move: CAN traffic, the leg's loads, the cubic.
  scope_test(slave_deterministic ${scope_check} deterministic ${scope} ${PROJECT_BINARY_DIR}/firmware/slave.so
             slave 3.2)
  # Eight units for 3.2 s: calibration and every unit's move on one bus.
  scope_test(robot_deterministic ${scope_check} deterministic ${scope} ${PROJECT_BINARY_DIR}/firmware/slave.so
             robot 3.2)
  # Exact periods and widths in Tcy: timing.  Identical outputs (two runs, with and without
  # spin fast-forward, unit 0 alone and among eight): determinism.
  set_tests_properties(cli_scope_slave_default_board cli_scope_robot PROPERTIES LABELS "cli;timing")
  set_tests_properties(cli_scope_slave_deterministic cli_scope_robot_unit0 cli_scope_robot_deterministic
                       PROPERTIES LABELS "cli;determinism")
endif()
# A slave firmware that faults: exit 1, the fault named, the outputs written.
scope_test(firmware_fault ${scope_check} fault ${scope} ${PROJECT_BINARY_DIR}/tests/cli/cli_fault_div0.so)
