cmake_minimum_required(VERSION 3.16)
project(pamor VERSION 0.1.0 DESCRIPTION "Real-time parameterized affective motion generation for the Unitree G1" LANGUAGES CXX)

# --- what to build ------------------------------------------------------------------------------
option(PAMOR_BUILD_TOOLS "Build the pamor command-line program" ON)
option(PAMOR_BUILD_TESTS "Build the tests" ON)
option(PAMOR_BUILD_EXAMPLES "Build the examples (each also runs as a test)" ON)
option(PAMOR_BUILD_BENCHMARKS "Build the micro-benchmarks in bench/ (pamor bench is part of the tools)" ON)
option(PAMOR_WITH_MUJOCO "Build plugins/mujoco (needs libmujoco-dev)" ON)
option(PAMOR_WITH_LCM "Build plugins/lcm (needs liblcm-dev)" ON)
option(PAMOR_WITH_DDS "Build plugins/dds (needs CycloneDDS)" ON)
option(PAMOR_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
set(PAMOR_SANITIZE "" CACHE STRING "Sanitizers for tests and tools, e.g. address,undefined")
option(PAMOR_STATIC "Link executables fully static (Jetson deployment from a newer glibc)" OFF)
if(PAMOR_STATIC)
  add_link_options(-static)
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(PamorDependencies)   # Eigen3, xsimd (with Debian's xtl work-around), Threads
include(PamorWarnings)
include(PamorSimd)       # PAMOR_NATIVE, pamor_target_simd()

# --- the header-only core -----------------------------------------------------------------------
add_library(pamor_core INTERFACE)
add_library(pamor::core ALIAS pamor_core)
set_target_properties(pamor_core PROPERTIES EXPORT_NAME core)
target_include_directories(pamor_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pamor_core INTERFACE Eigen3::Eigen xsimd Threads::Threads)  # the optional worker pool
target_compile_features(pamor_core INTERFACE cxx_std_17)

# Where the shipped data (robot model, fixtures) lives, for tools and tests in the build tree.
set(PAMOR_ASSETS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")

# Before the plugins: their tests are only registered with ctest where testing is already enabled.
if(PAMOR_BUILD_TESTS)
  enable_testing()
endif()

# --- plugins: each is skipped, with a message, when its dependency is missing --------------------
set(PAMOR_ENABLED_PLUGINS "")
foreach(plugin mujoco lcm dds)
  string(TOUPPER ${plugin} PLUGIN)
  if(PAMOR_WITH_${PLUGIN})
    add_subdirectory(plugins/${plugin})
  else()
    message(STATUS "pamor: plugin '${plugin}' disabled (PAMOR_WITH_${PLUGIN}=OFF)")
  endif()
endforeach()

if(PAMOR_BUILD_TOOLS)
  add_subdirectory(tools)
endif()

if(PAMOR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(PAMOR_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(PAMOR_BUILD_EXAMPLES)
  if(NOT PAMOR_BUILD_TESTS)
    enable_testing()
  endif()
  add_subdirectory(examples)
endif()

# --- install: headers, the core target and pamorConfig.cmake -------------------------------------
install(DIRECTORY include/pamor DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS pamor_core EXPORT pamorTargets)
install(EXPORT pamorTargets NAMESPACE pamor:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pamor)
configure_package_config_file(cmake/pamorConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/pamorConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pamor PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pamorConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pamorConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/pamorConfigVersion.cmake
  cmake/PamorXsimd.cmake cmake/PamorFindMujoco.cmake cmake/PamorFindOffscreenGL.cmake cmake/PamorSimd.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pamor)
install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pamor/assets)

message(STATUS "pamor ${PROJECT_VERSION}: plugins [${PAMOR_ENABLED_PLUGINS}]")
