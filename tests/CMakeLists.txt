find_package(GTest REQUIRED)
include(GoogleTest)
add_subdirectory(ga)
add_subdirectory(geo)
