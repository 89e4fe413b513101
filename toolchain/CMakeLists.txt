# The firmware toolchain: the LLVM pass plugin, the cost profiles, the
# firmware runtime stub (fwrt/) and the compile driver pic18-cc. Defines
# pic18_add_firmware() for every directory added after this one.
find_package(LLVM 14 REQUIRED CONFIG HINTS /usr/lib/llvm-14/lib/cmake/llvm)
find_program(PIC18_CLANG NAMES clang-14 HINTS ${LLVM_TOOLS_BINARY_DIR} REQUIRED)

# Set by toolchain/gen when it generates p18f258.h and xc.h.
if(NOT PIC18_INCLUDE_DIR)
  set(PIC18_INCLUDE_DIR ${CMAKE_BINARY_DIR}/include CACHE INTERNAL "Generated PIC18 headers")
endif()
set(PIC18_COST_DIR ${CMAKE_CURRENT_SOURCE_DIR}/costs CACHE INTERNAL "PIC18 cost profiles")
set(PIC18_FWRT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fwrt CACHE INTERNAL "Firmware runtime stub")
# SDCC's PIC16 port as scripts/build-sdcc installs it; pic18-cc --hex uses it.
if(DEFINED ENV{PIC18SIM_SDCC_DIR})
  set(sdcc_default $ENV{PIC18SIM_SDCC_DIR})
else()
  set(sdcc_default /var/cache/pic18sim/sdcc)
endif()
set(PIC18_SDCC_DIR ${sdcc_default} CACHE PATH "SDCC's PIC16 port, built by scripts/build-sdcc")
set(PIC18_SDCC_COMPAT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/sdcc CACHE INTERNAL "xc.h for SDCC")
set(PIC18_LLVM_TOOLS_DIR ${LLVM_TOOLS_BINARY_DIR} CACHE INTERNAL "opt, FileCheck and not for the tests")
# Fixed so that pic18-cc can be configured with it.
set(PIC18_PLUGIN_DIR ${CMAKE_BINARY_DIR}/lib)
set(PIC18_PLUGIN ${PIC18_PLUGIN_DIR}/libPic18Pass.so CACHE INTERNAL "The pass plugin")

add_subdirectory(pass)

configure_file(pic18-cc.in ${CMAKE_BINARY_DIR}/bin/pic18-cc @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(PIC18_CC ${CMAKE_BINARY_DIR}/bin/pic18-cc CACHE INTERNAL "The firmware compile driver")

include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/Pic18Firmware.cmake)
