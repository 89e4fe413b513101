# The slave's control modules on the host, compiled by the host C compiler
# against test doubles: MyMATHS, DATA and TRAJECTORY with a recording
# servoRequest; SERVO with a fake PIC2.
set(control_fw ${PROJECT_SOURCE_DIR}/firmware/slave)
function(control_host_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PRIVATE ${control_fw} ${PROJECT_SOURCE_DIR}/firmware/common)
  # The manual's abs(short) -> unsigned is not the C library's abs(int).
  target_compile_options(${name} PRIVATE -fno-builtin-abs -Wall -Wextra)
endfunction()
control_host_library(control_trajectory_host ${control_fw}/MyMATHS.c ${control_fw}/DATA.c
  ${control_fw}/TRAJECTORY.c fake_database.c fake_servo_request.c)
control_host_library(control_servo_host ${control_fw}/MyMATHS.c ${control_fw}/DATA.c
  ${control_fw}/SERVO.c fake_database.c fake_pic2.c)

add_executable(test_control_unit test_mymaths.cpp test_data.cpp test_trajectory.cpp)
target_link_libraries(test_control_unit PRIVATE control_trajectory_host pic18plant GTest::gtest_main)
target_compile_definitions(test_control_unit PRIVATE PIC18_PLANT_DIR="${PROJECT_SOURCE_DIR}/plant")
gtest_discover_tests(test_control_unit PROPERTIES LABELS unit)

add_executable(test_servo_unit test_servo.cpp)
target_link_libraries(test_servo_unit PRIVATE control_servo_host GTest::gtest_main)
gtest_discover_tests(test_servo_unit PROPERTIES LABELS unit)

# The control loop in the loop: the slave firmware on the slave rig.
add_executable(test_control_loop test_closed_loop.cpp)
target_link_libraries(test_control_loop PRIVATE pic18boards GTest::gtest_main)
target_compile_definitions(test_control_loop PRIVATE SLAVE_FIRMWARE="$<TARGET_PROPERTY:slave,FIRMWARE_FILE>")
add_dependencies(test_control_loop slave)
fil_tests(test_control_loop test_closed_loop.cpp)
