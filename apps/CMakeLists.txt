add_subdirectory(pic18sim)
add_subdirectory(scope)
