# pic18_add_firmware(NAME SOURCES a.c ... [INCLUDE_DIRS dir ...] [DEFINES N[=V] ...]
#                    [PROFILE profile] [OPT level])
#
# Builds ${CMAKE_CURRENT_BINARY_DIR}/NAME.so with pic18-cc and adds the target
# NAME, whose FIRMWARE_FILE property is that path. Rebuilds when a source or
# header, the pass plugin, the runtime stub, the cost profile or the generated
# register headers change. Included by toolchain/CMakeLists.txt.
function(pic18_add_firmware name)
  cmake_parse_arguments(PARSE_ARGV 1 fw "" "PROFILE;OPT" "SOURCES;INCLUDE_DIRS;DEFINES")
  if(fw_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "pic18_add_firmware(${name}): unexpected arguments: ${fw_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT fw_SOURCES)
    message(FATAL_ERROR "pic18_add_firmware(${name}): no SOURCES")
  endif()
  if(NOT fw_PROFILE)
    set(fw_PROFILE xc8-pro)
  endif()
  set(cost_table ${PIC18_COST_DIR}/${fw_PROFILE}.cost)
  if(NOT EXISTS ${cost_table})
    message(FATAL_ERROR "pic18_add_firmware(${name}): unknown PROFILE ${fw_PROFILE}")
  endif()

  set(output ${CMAKE_CURRENT_BINARY_DIR}/${name}.so)
  set(args --profile ${fw_PROFILE} --depfile ${output}.d)
  if(fw_OPT)
    list(APPEND args -O ${fw_OPT})
  endif()
  foreach(dir IN LISTS fw_INCLUDE_DIRS)
    cmake_path(ABSOLUTE_PATH dir BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    list(APPEND args -I ${dir})
  endforeach()
  foreach(define IN LISTS fw_DEFINES)
    list(APPEND args -D ${define})
  endforeach()
  set(sources)
  foreach(source IN LISTS fw_SOURCES)
    cmake_path(ABSOLUTE_PATH source BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    list(APPEND sources ${source})
  endforeach()

  set(depends ${sources} Pic18Pass ${PIC18_CC} ${PIC18_FWRT_DIR}/pic18_fwrt.c ${PIC18_FWRT_DIR}/pic18_abi.h
              ${cost_table})
  if(TARGET pic18_headers)
    list(APPEND depends pic18_headers)
  endif()
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${PIC18_CC} ${args} -o ${output} ${sources}
    DEPENDS ${depends}
    DEPFILE ${output}.d
    COMMENT "Building PIC18 firmware ${name}"
    VERBATIM)
  add_custom_target(${name} ALL DEPENDS ${output})
  set_target_properties(${name} PROPERTIES FIRMWARE_FILE ${output})
endfunction()
