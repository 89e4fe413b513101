# The apps' libraries from Debian 12 (scripts/install-deps): libcli11-dev,
# libfmt-dev.
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)

add_subdirectory(pic18sim)
add_subdirectory(scope)
