# The slave rig and the master stand-in (boards/), with small test firmwares.
set(boards_fw_includes ${PROJECT_SOURCE_DIR}/firmware/common ${PROJECT_SOURCE_DIR}/tests/fil/fw)
pic18_add_firmware(boards_rig_wiring SOURCES fw/rig_wiring.c INCLUDE_DIRS ${boards_fw_includes})
pic18_add_firmware(boards_can_answer SOURCES fw/can_answer.c INCLUDE_DIRS ${boards_fw_includes})

add_executable(test_boards test_master_standin.cpp test_slave_rig.cpp)
target_link_libraries(test_boards PRIVATE pic18boards GTest::gtest_main)
target_compile_definitions(test_boards PRIVATE FIRMWARE_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  PLANT_DIR="${PROJECT_SOURCE_DIR}/plant")
add_dependencies(test_boards boards_rig_wiring boards_can_answer)
gtest_discover_tests(test_boards PROPERTIES LABELS unit)
