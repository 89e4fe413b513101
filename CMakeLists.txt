cmake_minimum_required(VERSION 3.25)
project(pic18sim VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Optimised for speed by default (-O3 with link-time optimisation: the hot
# paths cross the kernel, peripheral and MCU libraries), which the README's
# speed table is measured with, and profile-guided (cmake/Pgo.cmake).
# -DCMAKE_BUILD_TYPE=RelWithDebInfo for profiling with line numbers;
# -DPIC18SIM_LTO=OFF -DPIC18SIM_PGO=OFF for quicker builds and relinks.
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
option(PIC18SIM_LTO "Link-time optimisation" ON)
if(PIC18SIM_LTO)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT ipo_supported OUTPUT ipo_output LANGUAGES C CXX)
  if(NOT ipo_supported)
    message(FATAL_ERROR "link-time optimisation is not supported here (-DPIC18SIM_LTO=OFF to build without): ${ipo_output}")
  endif()
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
endif()
# GCC 12 at -O3 warns about std::string's own inlined code when a literal is
# appended (GCC bugs 105329, 105651): false positives, fixed in GCC 13.  The
# profile's inlining brings out their -Wstringop-overflow form as well.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set(gcc12_false_warnings -Wno-restrict -Wno-stringop-overread -Wno-stringop-overflow)
  add_compile_options("$<$<COMPILE_LANGUAGE:CXX>:${gcc12_false_warnings}>")
  # Link-time optimisation inlines again, and warns again.
  add_link_options("$<$<LINK_LANGUAGE:CXX>:${gcc12_false_warnings}>")
endif()

find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_package(GTest REQUIRED)
include(GoogleTest)
enable_testing()

# Generated register header and register table (toolchain/gen).
add_subdirectory(toolchain/gen)
# LLVM pass plugin, cost tables, firmware runtime stub, pic18-cc, pic18_add_firmware().
add_subdirectory(toolchain)
# Profile-guided optimisation of what follows.
include(${PROJECT_SOURCE_DIR}/cmake/Pgo.cmake)
# What follows under ThreadSanitizer (scripts/tsan-check): the simulator's
# threads, not the toolchain, whose pass plugin loads into clang.
option(PIC18SIM_TSAN "Build the simulator under ThreadSanitizer (with -DPIC18SIM_PGO=OFF)" OFF)
if(PIC18SIM_TSAN)
  if(PIC18SIM_PGO)
    message(FATAL_ERROR "-DPIC18SIM_TSAN=ON needs -DPIC18SIM_PGO=OFF (the training would run instrumented twice)")
  endif()
  add_compile_options(-fsanitize=thread)
  add_link_options(-fsanitize=thread)
endif()
# The MCU model: kernel, peripherals, the chip, inputs and outputs.
add_subdirectory(kernel)
add_subdirectory(periph)
# The instruction-set core for real .hex firmware (isa/).
add_subdirectory(isa)
add_subdirectory(mcu)
add_subdirectory(io)
# The CAN bus model (can/): nodes, arbitration, error confinement, faults, candump log.
add_subdirectory(can)
# External parts on the boards (analog multiplexer, ...).
add_subdirectory(plant)
add_subdirectory(firmware)
# Boards on the bench: the slave rig and the master stand-in (boards/).
add_subdirectory(boards)
add_subdirectory(lcm)
add_subdirectory(apps)
add_subdirectory(tests)
add_subdirectory(pc)
add_subdirectory(bench)
pgo_use_profile()
