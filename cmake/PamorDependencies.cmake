find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(${CMAKE_CURRENT_LIST_DIR}/PamorXsimd.cmake)
find_package(Threads REQUIRED)
