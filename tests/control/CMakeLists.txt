# The slave's control modules on the host: MyMATHS, DATA and TRAJECTORY
# compiled by the host C compiler against a test double of the database.
add_library(control_modules_host STATIC
  ${PROJECT_SOURCE_DIR}/firmware/slave/MyMATHS.c
  ${PROJECT_SOURCE_DIR}/firmware/slave/DATA.c
  ${PROJECT_SOURCE_DIR}/firmware/slave/TRAJECTORY.c
  fake_database.c)
target_include_directories(control_modules_host PRIVATE
  ${PROJECT_SOURCE_DIR}/firmware/slave ${PROJECT_SOURCE_DIR}/firmware/common)
# The manual's abs(short) -> unsigned is not the C library's abs(int).
target_compile_options(control_modules_host PRIVATE -fno-builtin-abs -Wall -Wextra)

add_executable(test_control_unit test_mymaths.cpp test_data.cpp test_trajectory.cpp)
target_link_libraries(test_control_unit PRIVATE control_modules_host pic18plant GTest::gtest_main)
target_compile_definitions(test_control_unit PRIVATE PIC18_PLANT_DIR="${PROJECT_SOURCE_DIR}/plant")
gtest_discover_tests(test_control_unit PROPERTIES LABELS unit)

# The control loop in the loop: the slave firmware on the slave rig.
add_executable(test_control_loop test_closed_loop.cpp)
target_link_libraries(test_control_loop PRIVATE pic18boards GTest::gtest_main)
target_compile_definitions(test_control_loop PRIVATE SLAVE_FIRMWARE="$<TARGET_PROPERTY:slave,FIRMWARE_FILE>")
add_dependencies(test_control_loop slave)
fil_tests(test_control_loop test_closed_loop.cpp)
