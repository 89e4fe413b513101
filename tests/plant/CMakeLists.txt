# The plant's parts on their own: servos, the leg, the presets file.
function(pic18_plant_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE pic18plant GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE PIC18_PLANT_DIR="${PROJECT_SOURCE_DIR}/plant")
  gtest_discover_tests(${name} PROPERTIES LABELS unit)
endfunction()

pic18_plant_test(test_servo test_servo.cpp)
pic18_plant_test(test_leg test_leg.cpp)
pic18_plant_test(test_servo_adc test_servo_adc.cpp)
target_include_directories(test_servo_adc PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
pic18_plant_test(test_body test_body.cpp)
