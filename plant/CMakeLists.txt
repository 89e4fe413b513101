# External parts on the boards, outside the MCU: analog multiplexer, ...
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# servo_spec.cpp reads servos.conf with toml++, header-only (libtomlplusplus-dev).
add_library(pic18plant STATIC analog_mux.cpp toml_file.cpp servo_spec.cpp servo.cpp leg.cpp body.cpp)
target_include_directories(pic18plant PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pic18plant PUBLIC pic18io Eigen3::Eigen)
target_compile_options(pic18plant PRIVATE -Wall -Wextra)
