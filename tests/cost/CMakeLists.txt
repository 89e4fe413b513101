# The cost model against real PIC18 code (docs/cost-model.md, "How accurate
# is it"). Label: fidelity.
#   cost.sdcc      every kernel of kernels/ built by SDCC (pic18-cc --hex) and
#                  timed in gpsim, against its host build (--profile sdcc) in
#                  pic18sim; mean and worst error within the doc's limits
#   cost.xc8-pro, cost.xc8-free
#                  the kernels of xc8/ against the published XC8 figures in
#                  their comments, within the doc's limits
# SDCC (scripts/build-sdcc) and gpsim must be there: a missing tool fails.
file(GLOB cost_kernels ${CMAKE_CURRENT_SOURCE_DIR}/kernels/*.c)
file(GLOB cost_xc8_kernels ${CMAKE_CURRENT_SOURCE_DIR}/xc8/*.c)
set(cost_check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cost_accuracy.py
  --pic18-cc ${PIC18_CC} --pic18sim $<TARGET_FILE:pic18sim> --check ${PROJECT_SOURCE_DIR}/docs/cost-model.md)

add_test(NAME cost.sdcc
  COMMAND ${cost_check} --profile sdcc --work ${CMAKE_CURRENT_BINARY_DIR}/work ${cost_kernels})
foreach(profile xc8-pro xc8-free)
  add_test(NAME cost.${profile}
    COMMAND ${cost_check} --profile ${profile} --published --work ${CMAKE_CURRENT_BINARY_DIR}/work ${cost_xc8_kernels})
endforeach()
set_tests_properties(cost.sdcc cost.xc8-pro cost.xc8-free PROPERTIES LABELS fidelity TIMEOUT 600)
