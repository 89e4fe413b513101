add_subdirectory(pic18sim)
