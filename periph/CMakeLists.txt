# The MCU model: core (time, events, fibers, loader) and the peripherals.
add_library(pic18periph STATIC
  adc.cpp analog.cpp can_module.cpp timer1.cpp timer2.cpp
  core.cpp fiber.cpp firmware.cpp interrupts.cpp mcu.cpp pin.cpp ports.cpp
  recorder.cpp sfr_bus.cpp system.cpp timer0.cpp vcd.cpp
  usart.cpp serial_line.cpp usart_pty.cpp)
target_include_directories(pic18periph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/toolchain/fwrt)
target_link_libraries(pic18periph PUBLIC pic18_sfr_map pic18can boost_context ${CMAKE_DL_LIBS})
target_compile_options(pic18periph PRIVATE -Wall -Wextra)
