# Register-level and component unit tests (no firmware).
function(pic18_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE pic18periph GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS unit)
endfunction()

pic18_unit_test(test_core test_core.cpp)
pic18_unit_test(test_timer0 test_timer0.cpp)
pic18_unit_test(test_interrupts test_interrupts.cpp)
pic18_unit_test(test_ports test_ports.cpp)
pic18_unit_test(test_vcd test_vcd.cpp)
pic18_unit_test(test_usart test_usart.cpp)
