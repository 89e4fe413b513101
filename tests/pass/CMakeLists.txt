# Tests of the pass plugin and pic18-cc: IR and driver tests with RUN: lines
# (run-test.py, FileCheck), and a two-file firmware that a small loader runs
# through the ABI. Label: unit.
set(pass_ir_tests
  calls.ll
  cost-segments.ll
  cost-values.ll
  driver.test
  hex-driver.test
  dyn-access.ll
  entry-points.ll
  errors.ll
  profiles.ll
  sfr-access.ll
  sfr-multibyte.ll
  spin-loops.ll
  widths.ll
  compiler-idioms.ll
)
foreach(test IN LISTS pass_ir_tests)
  add_test(NAME pass.${test}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run-test.py ${CMAKE_CURRENT_SOURCE_DIR}/${test}
            --plugin ${PIC18_PLUGIN} --tools ${PIC18_LLVM_TOOLS_DIR} --pic18-cc ${PIC18_CC}
            --work ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(pass.${test} PROPERTIES LABELS unit)
endforeach()

pic18_add_firmware(pass_abi_fw SOURCES abi/fw_main.c abi/fw_isr.c)
add_executable(pass_abi_loader abi/loader.c)
target_include_directories(pass_abi_loader PRIVATE ${PIC18_FWRT_DIR})
target_link_libraries(pass_abi_loader PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(pass_abi_loader pass_abi_fw)

set(pass_abi_fw_file $<TARGET_PROPERTY:pass_abi_fw,FIRMWARE_FILE>)
add_test(NAME pass.abi.exports COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check-exports.py ${pass_abi_fw_file})
add_test(NAME pass.abi.run COMMAND pass_abi_loader ${pass_abi_fw_file})
set_tests_properties(pass.abi.exports pass.abi.run PROPERTIES LABELS unit)
