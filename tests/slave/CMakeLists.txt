# The slave firmware's timing regressions on the slave rig (boards/).
slave_firmware(slave_nominal)

add_executable(test_slave test_pwm.cpp)
target_link_libraries(test_slave PRIVATE pic18boards GTest::gtest_main)
target_include_directories(test_slave PRIVATE ${PROJECT_SOURCE_DIR}/firmware/common)
target_compile_definitions(test_slave PRIVATE FIRMWARE_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(test_slave slave_nominal)
gtest_add_tests(TARGET test_slave SOURCES test_pwm.cpp TEST_LIST slave_found)
set_tests_properties(${slave_found} PROPERTIES LABELS "fil;timing")
