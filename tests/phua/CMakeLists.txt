# End-to-end checks of phua-sim (docs/phua-sim.md): options and errors with
# the runner's checker, then the robot's own checks (phua_check.py).
set(phua $<TARGET_FILE:phua-sim>)
set(cli_check ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/cli/cli_check.py)
set(phua_check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/phua_check.py)

function(phua_cli_test name)
  add_test(NAME phua_${name} COMMAND ${cli_check} ${ARGN})
  set_tests_properties(phua_${name} PROPERTIES LABELS cli TIMEOUT 60)
endfunction()

function(phua_test name)
  add_test(NAME phua_${name} COMMAND ${phua_check} ${ARGN})
  set_tests_properties(phua_${name} PROPERTIES LABELS phua TIMEOUT 120)
endfunction()

# --help lists the options of docs/phua-sim.md's table, no more, no fewer.
phua_cli_test(help help ${phua} ${PROJECT_SOURCE_DIR}/docs/phua-sim.md)
phua_cli_test(unknown_option error ${phua} 2 "unknown option '--frobnicate'" --frobnicate)
phua_cli_test(bad_pace error ${phua} 2 "--pace wants a number >= 0 .*, not '-1'" --pace -1)
phua_cli_test(bad_seconds error ${phua} 2 "--seconds wants simulated seconds > 0 and at most 86400, not '0'" --seconds 0)
phua_cli_test(trace_without_prefix error ${phua} 2 "--trace: 'RC0' is not MCU.PIN" --vcd x.vcd --trace RC0)
phua_cli_test(trace_bad_unit error ${phua} 2 "--trace: 'scu8.RC0' is not MCU.PIN" --vcd x.vcd --trace scu8.RC0)
phua_cli_test(trace_twice error ${phua} 2 "--trace names scu3.RC0 twice" --vcd x.vcd --trace scu3.RC0,scu3.RC0)
phua_cli_test(vcd_without_trace error ${phua} 2 "--vcd FILE needs --trace PINS" --vcd x.vcd)
phua_cli_test(trace_without_vcd error ${phua} 2 "--trace PINS needs --vcd FILE" --trace master.RC6)
phua_cli_test(bad_can_fault error ${phua} 2 "--can-fault: bad CAN fault \"frobnicate\"" --can-fault frobnicate)
# Nodes 0..8: the master and the eight units.
phua_cli_test(can_fault_no_node error ${phua} 2 "--can-fault babble:node=9:id=0x7FF: CAN fault names node 9, which is not attached"
               --can-fault babble:node=9:id=0x7FF)
# Checked before the run: with no --seconds the run would last until a signal.
phua_cli_test(unwritable_vcd error ${phua} 2 "cannot write /nonexistent/dir/x.vcd" --vcd /nonexistent/dir/x.vcd --trace master.RC6)
phua_cli_test(unwritable_can_log error ${phua} 2 "cannot write /nonexistent/dir/x.log" --can-log /nonexistent/dir/x.log)
phua_cli_test(missing_firmware error ${phua} 1 "nope.so: cannot open" --master-firmware ${CMAKE_CURRENT_BINARY_DIR}/nope.so)

phua_test(run_figures figures ${phua})
phua_test(deterministic deterministic ${phua})
phua_test(pty pty ${phua})
phua_test(sigint sigint ${phua})
phua_test(moves_one_unit moves-one-unit ${phua})
phua_test(lean lean ${phua})
# The runner's fault firmware (tests/cli) as the master.
phua_test(master_fault master-fault ${phua} ${PROJECT_BINARY_DIR}/tests/cli/cli_fault_null.so)

# The bus opened to host tools (docs/can-tools.md): python-can through
# --can-slcan, an unopened port changing nothing, a --can-log decoded with
# cantools and the generated database.
function(phua_can_test name check)
  add_test(NAME phua_${name} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/can_check.py ${check} ${phua}
                                     ${PHUA_DBC})
  set_tests_properties(phua_${name} PROPERTIES LABELS phua TIMEOUT 120)
endfunction()
phua_can_test(slcan_python_can slcan)
phua_can_test(slcan_closed_port closed-port)
phua_can_test(dbc_decode_can_log dbc-decode)
phua_cli_test(can_socket_no_kernel error ${phua} 1
              "--can-socket vcan0: (this kernel has no CAN support \\(AF_CAN\\).*modprobe vcan. ip link add dev vcan0 type vcan. ip link set up vcan0$|no such network interface)"
              --can-socket vcan0 --seconds 0.01 --pace 0)
phua_cli_test(can_slcan_not_symlink error ${phua} 1 "exists and is not a symlink" --can-slcan ${CMAKE_CURRENT_SOURCE_DIR}/can_check.py --seconds 0.01)

# The robot's outputs (phua-sim's JSON, VCD and candump log with babbling
# nodes; scope --board robot's table and VCD) against digests recorded from
# the build before the CAN bus took robot frames at once (decisions C21), and
# one slave board's 6 s table and VCD (they follow the A/D's codes) recorded
# from the build before the A/D followed the servo lines in closed form (A12).
# A change meant to alter them records new ones: golden_check.py record PHUA SCOPE FILE.
add_test(NAME phua_outputs_unchanged
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/golden_check.py check ${phua} $<TARGET_FILE:scope>
                 ${CMAKE_CURRENT_SOURCE_DIR}/golden.sha256)
set_tests_properties(phua_outputs_unchanged PROPERTIES LABELS "phua;determinism" TIMEOUT 300)
# The same digests with the MCUs on 2 and 3 host threads (blocks of 5+4 and
# 3+3+3 MCUs in phua-sim, 4+5 and 3+3+3 in scope's robot board; decisions J1).
foreach(threads 2 3)
    add_test(NAME phua_outputs_unchanged_threads${threads}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/golden_check.py check ${phua}
                     $<TARGET_FILE:scope> ${CMAKE_CURRENT_SOURCE_DIR}/golden.sha256 ${threads})
    set_tests_properties(phua_outputs_unchanged_threads${threads} PROPERTIES LABELS "phua;determinism" TIMEOUT 300)
endforeach()
