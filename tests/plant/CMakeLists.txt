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
# The A/D on a servo line in closed form against its old integration (decisions A12).
add_executable(test_adc_reference test_adc_reference.cpp)
target_link_libraries(test_adc_reference PRIVATE pic18plant GTest::gtest_main)
target_compile_definitions(test_adc_reference PRIVATE PIC18_PLANT_DIR="${PROJECT_SOURCE_DIR}/plant")
target_include_directories(test_adc_reference PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
# One ctest test for the executable: gtest_discover_tests cannot give two labels.
add_test(NAME AdcReference COMMAND test_adc_reference)
set_tests_properties(AdcReference PROPERTIES LABELS "unit;determinism" TIMEOUT 120)
