# Register headers generated from gputils' p18f258.inc (gen_p18f258.py):
#   p18f258.h, xc.h   included by firmware (through pic18-cc / pic18_add_firmware)
#   pic18/sfr_map.h   the same register map for the simulator (target pic18_sfr_map)

find_file(PIC18_P18F258_INC p18f258.inc
  PATHS /usr/share/gputils/header
  NO_DEFAULT_PATH
  DOC "gputils' p18f258.inc, the source of every register name, address and bit")
if(NOT PIC18_P18F258_INC)
  message(FATAL_ERROR
    "p18f258.inc not found in /usr/share/gputils/header: install gputils "
    "(Debian: apt-get install gputils-common) or pass -DPIC18_P18F258_INC=/path/to/p18f258.inc")
endif()

set(PIC18_INCLUDE_DIR ${CMAKE_BINARY_DIR}/include CACHE INTERNAL
  "Generated PIC18F258 headers: p18f258.h, xc.h, pic18/sfr_map.h")

set(pic18_generated_headers
  ${PIC18_INCLUDE_DIR}/p18f258.h
  ${PIC18_INCLUDE_DIR}/xc.h
  ${PIC18_INCLUDE_DIR}/pic18/sfr_map.h)

add_custom_command(
  OUTPUT ${pic18_generated_headers}
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/gen_p18f258.py
          ${PIC18_P18F258_INC} ${PIC18_INCLUDE_DIR}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gen_p18f258.py ${PIC18_P18F258_INC}
  COMMENT "Generating PIC18F258 headers from ${PIC18_P18F258_INC}"
  VERBATIM)

add_custom_target(pic18_headers DEPENDS ${pic18_generated_headers})

# Simulator code links this to include <pic18/sfr_map.h>; the dependency on an
# interface library is passed on to whatever links it, so the headers exist first.
add_library(pic18_sfr_map INTERFACE)
target_include_directories(pic18_sfr_map INTERFACE ${PIC18_INCLUDE_DIR})
add_dependencies(pic18_sfr_map pic18_headers)
