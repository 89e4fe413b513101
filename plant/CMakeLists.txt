# External parts on the boards, outside the MCU: analog multiplexer, ...
add_library(pic18plant STATIC analog_mux.cpp)
target_include_directories(pic18plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pic18plant PUBLIC pic18periph)
target_compile_options(pic18plant PRIVATE -Wall -Wextra)
