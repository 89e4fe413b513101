# scope: a board under a logic analyser (docs/scope.md).  The pure parts
# (PWM statistics, PNG encoding, rasterising, options) are a library for
# the unit tests.
add_library(scopelib STATIC pwm_stats.cpp png.cpp font.cpp raster.cpp plot.cpp options.cpp bench.cpp)
target_include_directories(scopelib PUBLIC ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(scopelib PUBLIC pic18boards pic18cli PRIVATE fmt::fmt)
target_compile_options(scopelib PRIVATE -Wall -Wextra)

add_executable(scope main.cpp)
target_link_libraries(scope PRIVATE scopelib pic18summary)
target_compile_options(scope PRIVATE -Wall -Wextra)
# The slave firmware of this build tree (target `slave`, firmware/slave).
target_compile_definitions(scope PRIVATE SCOPE_SLAVE_FIRMWARE="${PROJECT_BINARY_DIR}/firmware/slave.so")
set_target_properties(scope PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
