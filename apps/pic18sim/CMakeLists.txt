add_executable(pic18sim main.cpp options.cpp summary.cpp)
target_link_libraries(pic18sim PRIVATE pic18periph)
target_compile_options(pic18sim PRIVATE -Wall -Wextra)
set_target_properties(pic18sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
