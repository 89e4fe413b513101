add_subdirectory(gen)
add_subdirectory(unit)
