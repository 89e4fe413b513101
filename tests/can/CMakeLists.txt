# The CAN bus model, with scripted nodes (no MCU).
function(pic18_can_executable name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE pic18can GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    CAN_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}" CAN_PYTHON="${Python3_EXECUTABLE}")
endfunction()

foreach(t frame confinement faults bus log gateway slcan)
  pic18_can_executable(test_can_${t} test_${t}.cpp)
  gtest_discover_tests(test_can_${t} PROPERTIES LABELS unit)
endforeach()

# Under ThreadSanitizer, which exits with status 66 on a data race.
add_executable(test_can_bus_threads test_bus_threads.cpp)
target_link_libraries(test_can_bus_threads PRIVATE pic18can_tsan GTest::gtest_main)
target_compile_options(test_can_bus_threads PRIVATE -fsanitize=thread)
gtest_discover_tests(test_can_bus_threads PROPERTIES LABELS unit)

# Bus timing claims (frame durations, arbitration, recovery instants).  Two
# labels: gtest_discover_tests cannot pass a list, so these are found in the
# source at configure time.
pic18_can_executable(test_can_timing test_timing.cpp)
gtest_add_tests(TARGET test_can_timing TEST_LIST can_timing_tests)
set_tests_properties(${can_timing_tests} PROPERTIES LABELS "unit;timing")
