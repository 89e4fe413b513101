# Firmware-in-the-loop tests: small XC8-dialect firmwares run on the simulator,
# asserting on recorded edges and SFR accesses in cycles.
set(fil_firmware)
function(fil_firmware name source)
  pic18_add_firmware(fil_${name} SOURCES fw/${source} ${ARGN})
  list(APPEND fil_firmware fil_${name})
  set(fil_firmware ${fil_firmware} PARENT_SCOPE)
endfunction()

fil_firmware(t0_toggle t0_toggle.c)
fil_firmware(t0_toggle_ps4 t0_toggle.c DEFINES T0CON_VALUE=0xC1)
fil_firmware(t0_toggle_ps256 t0_toggle.c DEFINES T0CON_VALUE=0xC7)
fil_firmware(t0_toggle_ps256_t2 t0_toggle.c DEFINES T0CON_VALUE=0xC7 QUIET_PR2=99)
fil_firmware(t0_busy t0_busy.c)
fil_firmware(t0_poll t0_poll.c)
fil_firmware(t0_16bit t0_16bit.c)
fil_firmware(latency latency.c)
fil_firmware(priorities priorities.c)
fil_firmware(lost lost.c)
fil_firmware(lost_short lost.c DEFINES ISR_DELAY=100)
fil_firmware(instance_state instance_state.c)
fil_firmware(bad_pointer_absolute bad_pointer.c DEFINES ABSOLUTE)
fil_firmware(bad_pointer_outside bad_pointer.c)
fil_firmware(sfr_pointer sfr_pointer.c)

# gtest_discover_tests cannot give a test two labels; the names gtest_add_tests
# finds by scanning the sources at configure time can have both.
function(fil_tests target)
  gtest_add_tests(TARGET ${target} SOURCES ${ARGN} TEST_LIST found)
  set_tests_properties(${found} PROPERTIES LABELS "fil;timing")
endfunction()

add_executable(test_fil test_timer0_fil.cpp test_interrupts_fil.cpp)
target_link_libraries(test_fil PRIVATE pic18io GTest::gtest_main)
target_compile_definitions(test_fil PRIVATE FIRMWARE_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(test_fil ${fil_firmware})
fil_tests(test_fil test_timer0_fil.cpp test_interrupts_fil.cpp)

# Tracing window by window: the streamed VCD and the recorders' bound.
add_executable(test_trace_fil test_trace_fil.cpp)
target_link_libraries(test_trace_fil PRIVATE pic18io GTest::gtest_main)
target_compile_definitions(test_trace_fil PRIVATE FIRMWARE_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(test_trace_fil fil_t0_toggle fil_t0_toggle_ps4)
fil_tests(test_trace_fil test_trace_fil.cpp)

# Timer1, Timer2, A/D and the analog multiplexer.
fil_firmware(t1_16bit t1_16bit.c)
fil_firmware(t1_toggle t1_toggle.c)
fil_firmware(t1_toggle_8 t1_toggle.c DEFINES T1CON_VALUE=0xB1)
fil_firmware(t2_toggle t2_toggle.c)
fil_firmware(t2_toggle_4_10 t2_toggle.c DEFINES PR2_VALUE=249 T2CON_VALUE=0x4D)
fil_firmware(t2_toggle_16_16 t2_toggle.c DEFINES PR2_VALUE=9 T2CON_VALUE=0x7E)
fil_firmware(t2_toggle_4_3 t2_toggle.c DEFINES PR2_VALUE=255 T2CON_VALUE=0x15)
fil_firmware(adc_poll adc_poll.c)
fil_firmware(adc_poll_rc adc_poll.c DEFINES ADCON0_VALUE=0xC1)
fil_firmware(adc_poll_2tosc adc_poll.c DEFINES ADCON1_VALUE=0x8E ADCON0_VALUE=0x01)
fil_firmware(adc_poll_8tosc adc_poll.c DEFINES ADCON1_VALUE=0x8E ADCON0_VALUE=0x41)
fil_firmware(adc_poll_32tosc adc_poll.c DEFINES ADCON1_VALUE=0x8E ADCON0_VALUE=0x81)
fil_firmware(adc_mux adc_mux.c)
add_executable(test_analog_fil test_analog_fil.cpp)
target_link_libraries(test_analog_fil PRIVATE pic18plant GTest::gtest_main)
target_compile_definitions(test_analog_fil PRIVATE FIRMWARE_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(test_analog_fil fil_t1_16bit fil_t1_toggle fil_t1_toggle_8
  fil_t2_toggle fil_t2_toggle_4_10 fil_t2_toggle_16_16
  fil_t2_toggle_4_3 fil_adc_poll fil_adc_poll_rc fil_adc_poll_2tosc fil_adc_poll_8tosc fil_adc_poll_32tosc
  fil_adc_mux)
fil_tests(test_analog_fil test_analog_fil.cpp)

# USART: echo through a pseudo-terminal, overrun, baud mismatch.
fil_firmware(usart_echo usart_echo.c)
fil_firmware(usart_overrun usart_overrun.c)
fil_firmware(usart_tx_ready usart_tx_ready.c)
fil_firmware(usart_isr_echo usart_isr_echo.c)
add_executable(test_usart_fil test_usart_fil.cpp)
target_link_libraries(test_usart_fil PRIVATE pic18io GTest::gtest_main)
target_compile_definitions(test_usart_fil PRIVATE FIRMWARE_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(test_usart_fil fil_usart_echo fil_usart_overrun fil_usart_tx_ready fil_usart_isr_echo)
fil_tests(test_usart_fil test_usart_fil.cpp)

# CAN: two- and three-node systems on one bus at 1 Mbit/s.
fil_firmware(can_tx can_tx.c)
fil_firmware(can_tx_low can_tx.c DEFINES CAN_ID=0x080 CAN_DLC=1)
fil_firmware(can_tx_high can_tx.c DEFINES CAN_ID=0x100 CAN_DLC=1)
fil_firmware(can_tx_three can_tx.c DEFINES CAN_ID=0x120 CAN_DLC=1 N_FRAMES=3)
fil_firmware(can_tx_eight can_tx.c DEFINES CAN_ID=0x120 CAN_DLC=1 N_FRAMES=8)
fil_firmware(can_tx_500k can_tx.c DEFINES CAN_ID=0x080 CAN_DLC=1 CAN_BRP=3)
fil_firmware(can_rx can_rx.c)
fil_firmware(can_rx_filter can_rx.c DEFINES FILTER_ID=0x124 MASK=0x7FE)
fil_firmware(can_hold can_hold.c)
fil_firmware(can_hold_nodben can_hold.c DEFINES NO_DBEN)
fil_firmware(can_isr_rx can_isr_rx.c DEFINES HOLD_OFF=5000)
add_executable(test_can_fil test_can_fil.cpp)
target_link_libraries(test_can_fil PRIVATE pic18io GTest::gtest_main)
target_compile_definitions(test_can_fil PRIVATE FIRMWARE_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  CAN_PYTHON="${Python3_EXECUTABLE}" CAN_TEST_DIR="${PROJECT_SOURCE_DIR}/tests/can")
add_dependencies(test_can_fil fil_can_tx fil_can_tx_low fil_can_tx_high fil_can_tx_three fil_can_tx_eight fil_can_tx_500k
  fil_can_rx fil_can_rx_filter fil_can_hold fil_can_hold_nodben fil_can_isr_rx)
fil_tests(test_can_fil test_can_fil.cpp)
