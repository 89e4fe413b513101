# libPic18Pass.so: the LLVM 14 pass plugin (new pass manager). Its LLVM symbols
# resolve against the clang or opt process that loads it.
add_library(Pic18Pass MODULE
  CostModel.cpp
  CostTable.cpp
  CycleCharging.cpp
  Diagnostics.cpp
  HostCalls.cpp
  EntryPoints.cpp
  Patterns.cpp
  Plugin.cpp
  Runtime.cpp
  Segments.cpp
  SfrLowering.cpp
  SpinLoops.cpp
  WaitLoops.cpp
  Widths.cpp
)
target_include_directories(Pic18Pass SYSTEM PRIVATE ${LLVM_INCLUDE_DIRS})
target_include_directories(Pic18Pass PRIVATE ${PIC18_FWRT_DIR})
separate_arguments(pic18_llvm_definitions UNIX_COMMAND "${LLVM_DEFINITIONS}")
target_compile_options(Pic18Pass PRIVATE ${pic18_llvm_definitions} -Wall -Wextra -Wno-unused-parameter)
target_compile_definitions(Pic18Pass PRIVATE PIC18_COST_DIR="${PIC18_COST_DIR}")
if(NOT LLVM_ENABLE_RTTI)
  target_compile_options(Pic18Pass PRIVATE -fno-rtti)
endif()
set_target_properties(Pic18Pass PROPERTIES
  CXX_STANDARD 17
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${PIC18_PLUGIN_DIR})
