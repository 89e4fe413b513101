# Profile-guided optimisation of the simulator (GCC).  A first, instrumented
# build of this same source tree (under pgo/ in the build directory) builds
# the speed benchmarks and runs them once; the counts they leave steer the
# real build's inlining, block layout and branch order.  The workload is the
# benchmarks' own: the whole robot under a PC's polling and one slave unit.
# Code the training never runs (the instruction-set core, fault paths) is
# optimised as without a profile (-fprofile-partial-training).
#
# The profile is made once per build directory.  It goes stale as sources
# change, which costs speed, never correctness: a function whose code changed
# is compiled as if it had no profile.  To train again, delete pgo/ in the
# build directory and run cmake again; -DPIC18SIM_PGO=OFF to build without.
#
# Included after the firmware toolchain, so that the compile flags reach the
# simulator only; pgo_use_profile() after every target is defined makes the
# simulator's targets wait for the training.  Inside the training build
# PIC18SIM_PGO_GENERATE names the directory the counts go to.

# Without the profile (or inside the training build) the targets wait for nothing.
function(pgo_use_profile)
endfunction()

set(PIC18SIM_PGO_GENERATE "" CACHE PATH "Internal: the instrumented training build writes its profile here")
mark_as_advanced(PIC18SIM_PGO_GENERATE)

if(PIC18SIM_PGO_GENERATE)
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-fprofile-generate=${PIC18SIM_PGO_GENERATE}>
                      $<$<COMPILE_LANGUAGE:CXX>:-fprofile-prefix-path=${CMAKE_BINARY_DIR}>)
  add_link_options(-fprofile-generate=${PIC18SIM_PGO_GENERATE})
  return()
endif()

option(PIC18SIM_PGO "Profile-guided optimisation from a training run of the benchmarks (GCC)" ON)
if(NOT PIC18SIM_PGO)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  message(FATAL_ERROR "profile-guided optimisation is set up for GCC, not ${CMAKE_CXX_COMPILER_ID} "
                      "(-DPIC18SIM_PGO=OFF to build without)")
endif()

include(ExternalProject)
set(pgo_dir ${CMAKE_BINARY_DIR}/pgo)
set(pgo_profile ${pgo_dir}/profile)
# Without link-time optimisation the training build is quicker, and the
# counts are per function as compiled before any inlining, so they fit the
# real build's all the same.
ExternalProject_Add(pgo_training
  SOURCE_DIR ${PROJECT_SOURCE_DIR}
  BINARY_DIR ${pgo_dir}/build
  STAMP_DIR ${pgo_dir}/stamp
  TMP_DIR ${pgo_dir}/tmp
  CMAKE_ARGS -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
             -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
             -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}
             -DPython3_EXECUTABLE=${Python3_EXECUTABLE}
             -DPIC18SIM_LTO=OFF
             -DPIC18SIM_PGO_GENERATE=${pgo_profile}
  BUILD_COMMAND ${CMAKE_COMMAND} --build <BINARY_DIR> --target pic18bench-robot pic18bench-slave
  INSTALL_COMMAND ${CMAKE_COMMAND} -E rm -rf ${pgo_profile}
          COMMAND <BINARY_DIR>/bin/pic18bench-robot on 1
          COMMAND <BINARY_DIR>/bin/pic18bench-slave
  # Quiet unless a step fails; the logs stay in pgo/stamp.
  LOG_CONFIGURE ON
  LOG_BUILD ON
  LOG_INSTALL ON
  LOG_OUTPUT_ON_FAILURE ON)

add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-fprofile-use=${pgo_profile}>
                    $<$<COMPILE_LANGUAGE:CXX>:-fprofile-prefix-path=${CMAKE_BINARY_DIR}>
                    $<$<COMPILE_LANGUAGE:CXX>:-fprofile-partial-training>
                    # Tests and tools the training never runs have no counts.
                    $<$<COMPILE_LANGUAGE:CXX>:-Wno-missing-profile>
                    # A source edited after the training: its changed functions go without.
                    $<$<COMPILE_LANGUAGE:CXX>:-Wno-coverage-mismatch>)

# Every target of `dir` and below compiles after the training, but for the
# firmware toolchain's (included before this file, so never instrumented),
# which the training build needs as well.
function(pgo_wait_in dir)
  if(dir MATCHES "^${PROJECT_SOURCE_DIR}/toolchain")
    return()
  endif()
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY)$")
      add_dependencies(${t} pgo_training)
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(d IN LISTS subdirs)
    pgo_wait_in(${d})
  endforeach()
endfunction()

function(pgo_use_profile)
  pgo_wait_in(${PROJECT_SOURCE_DIR})
endfunction()
