# The CAN bus: frames, fault confinement, the multi-node bus, fault
# injection and the candump log.  Independent of the MCU model.
set(pic18can_sources
  bus.cpp candump.cpp confinement.cpp decoder.cpp faults.cpp frame.cpp gateway.cpp node.cpp slcan.cpp)
add_library(pic18can STATIC ${pic18can_sources})
target_include_directories(pic18can PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(pic18can PRIVATE -Wall -Wextra)

# The same under ThreadSanitizer, for the test of what MCUs on several host
# threads do to the bus inside one window (tests/can/test_bus_threads).
add_library(pic18can_tsan STATIC ${pic18can_sources})
target_include_directories(pic18can_tsan PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(pic18can_tsan PRIVATE -Wall -Wextra PUBLIC -fsanitize=thread)
target_link_options(pic18can_tsan PUBLIC -fsanitize=thread)
