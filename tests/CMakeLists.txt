add_subdirectory(gen)
add_subdirectory(unit)
add_subdirectory(fil)
add_subdirectory(cli)
