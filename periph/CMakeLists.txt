# The PIC18F258's peripherals, one per datasheet chapter.
add_library(pic18periph STATIC
  adc.cpp can_module.cpp interrupts.cpp ports.cpp timer0.cpp timer1.cpp timer2.cpp usart.cpp)
target_link_libraries(pic18periph PUBLIC pic18kernel pic18_sfr_map pic18can)
target_compile_options(pic18periph PRIVATE -Wall -Wextra)
