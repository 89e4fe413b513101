# The assembled chip (an Mcu: core, firmware and peripherals) and a System of
# several on one CAN bus.
add_library(pic18mcu STATIC mcu.cpp system.cpp window_threads.cpp block_balance.cpp firmware_file.cpp)
find_package(Threads REQUIRED)
target_link_libraries(pic18mcu PUBLIC pic18periph pic18_isa Threads::Threads)
target_compile_options(pic18mcu PRIVATE -Wall -Wextra)
