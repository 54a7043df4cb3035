cmake_minimum_required(VERSION 3.16)
project(pamor VERSION 0.1.0 DESCRIPTION "Real-time parameterized affective motion generation for the Unitree G1" LANGUAGES CXX)

# --- what to build ------------------------------------------------------------------------------
option(PAMOR_BUILD_TOOLS "Build the pamor command-line program" ON)
option(PAMOR_BUILD_TESTS "Build the tests" ON)
option(PAMOR_BUILD_EXAMPLES "Build the examples (each also runs as a test)" ON)
option(PAMOR_BUILD_BENCHMARKS "Build the micro-benchmarks in bench/ (pamor bench is part of the tools)" ON)
option(PAMOR_BUILD_PRESETS "Build pamor::generator_presets: the Generator of the shipped presets, compiled once" ON)
option(PAMOR_WITH_MUJOCO "Build plugins/mujoco (needs libmujoco-dev)" ON)
option(PAMOR_WITH_LCM "Build plugins/lcm (needs liblcm-dev)" ON)
option(PAMOR_WITH_DDS "Build plugins/dds (needs CycloneDDS)" ON)
option(PAMOR_WITH_WEB "Build plugins/web, the live web view (needs Boost.Beast: libboost-dev)" ON)
option(PAMOR_BUILD_FUZZERS "Build the libFuzzer harnesses in fuzz/ (Clang only; scripts/fuzz.sh runs them)" OFF)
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
include(PamorCpuVariants)  # PAMOR_CPU_DISPATCH: one pamor for every x86-64 CPU
include(PamorPlugins)    # pamor_add_plugin(), pamor_skip_plugin(), what the package config reports
if(PAMOR_BUILD_FUZZERS)
  include(PamorFuzzing)  # Clang check; libFuzzer instrumentation and sanitizers for everything
endif()

# `cmake --install` before `cmake --build`: stop with a message before anything is copied, rather
# than fail half-way (the core's headers installed, then no plugin library to copy). First among
# the install rules; the list of compiled files is written at the end of this file.
if(CMAKE_CONFIGURATION_TYPES)
  set(_pamor_install_check "${CMAKE_CURRENT_BINARY_DIR}/pamor_install_check-\${CMAKE_INSTALL_CONFIG_NAME}.cmake")
else()
  set(_pamor_install_check "${CMAKE_CURRENT_BINARY_DIR}/pamor_install_check.cmake")
endif()
install(CODE "include(\"${_pamor_install_check}\")")

# --- the header-only core -----------------------------------------------------------------------
add_library(pamor_core INTERFACE)
add_library(pamor::core ALIAS pamor_core)
set_target_properties(pamor_core PROPERTIES EXPORT_NAME core)
target_include_directories(pamor_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pamor_core INTERFACE Eigen3::Eigen xsimd Threads::Threads)  # the optional worker pool
target_compile_features(pamor_core INTERFACE cxx_std_17)

# --- pamor::generator_presets: Generator<SmallPreset / PaperPreset / TinyPreset>, compiled once ----
# (include/pamor/generator_presets.hpp declares them extern; the package component `presets`)
if(PAMOR_BUILD_PRESETS)
  add_library(pamor_generator_presets STATIC
    src/generator_preset_small.cpp src/generator_preset_paper.cpp src/generator_preset_tiny.cpp)
  add_library(pamor::generator_presets ALIAS pamor_generator_presets)
  set_target_properties(pamor_generator_presets PROPERTIES EXPORT_NAME generator_presets POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(pamor_generator_presets PUBLIC pamor::core)
  pamor_target_warnings(pamor_generator_presets)
  pamor_target_simd(pamor_generator_presets PUBLIC)  # consumers must see the Generator's layout as it was compiled
  install(TARGETS pamor_generator_presets EXPORT pamor_presetsTargets)
  install(EXPORT pamor_presetsTargets NAMESPACE pamor:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pamor)
  pamor_install_requires_built(pamor_generator_presets)
  pamor_component_built(presets)
else()
  pamor_component_skipped(presets "PAMOR_BUILD_PRESETS=OFF")
endif()

# Where the shipped data (robot model, fixtures) lives, for tools and tests in the build tree.
set(PAMOR_ASSETS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")

# Before the plugins: their tests are only registered with ctest where testing is already enabled,
# and they use pamor_add_test() (cmake/PamorTesting.cmake).
if(PAMOR_BUILD_TESTS)
  enable_testing()
  include(PamorTesting)
endif()

# --- plugins: each is skipped, with a message, when its dependency is missing --------------------
set(PAMOR_PLUGINS mujoco lcm dds web)
foreach(plugin IN LISTS PAMOR_PLUGINS)
  string(TOUPPER ${plugin} PLUGIN)
  if(PAMOR_WITH_${PLUGIN})
    add_subdirectory(plugins/${plugin})
  else()
    pamor_skip_plugin(${plugin} "PAMOR_WITH_${PLUGIN}=OFF")
  endif()
endforeach()
pamor_enabled_plugins(PAMOR_ENABLED_PLUGINS)

if(PAMOR_BUILD_TOOLS)
  add_subdirectory(tools)
endif()

if(PAMOR_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# The fuzz harnesses: libFuzzer programs with PAMOR_BUILD_FUZZERS, and with the tests their replay
# of fuzz/corpus and fuzz/regressions (ctest fuzz_replay_<target>).
if(PAMOR_BUILD_TESTS OR PAMOR_BUILD_FUZZERS)
  add_subdirectory(fuzz)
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
# The package's components and, for those not built, why: find_package(pamor COMPONENTS x) names it.
get_property(PAMOR_BUILT_COMPONENTS GLOBAL PROPERTY PAMOR_BUILT_COMPONENTS)
set(PAMOR_COMPONENT_REASONS "")
foreach(comp IN LISTS PAMOR_PLUGINS ITEMS presets)
  get_property(_why GLOBAL PROPERTY PAMOR_COMPONENT_WHY_${comp})
  if(NOT comp IN_LIST PAMOR_BUILT_COMPONENTS)
    string(REPLACE "\"" "'" _why "${_why}")
    string(APPEND PAMOR_COMPONENT_REASONS "set(_pamor_why_${comp} \"${_why}\")\n")
  endif()
endforeach()
configure_package_config_file(cmake/pamorConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/pamorConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pamor PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pamorConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pamorConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/pamorConfigVersion.cmake
  cmake/PamorXsimd.cmake cmake/PamorFindMujoco.cmake cmake/PamorFindOffscreenGL.cmake cmake/PamorSimd.cmake
  cmake/aarch64-toolchain.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pamor)
install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pamor/assets)


# The compiled files `cmake --install` copies, checked by the first install rule (above).
get_property(_pamor_binaries GLOBAL PROPERTY PAMOR_INSTALLED_BINARIES)
set(_pamor_check "set(_pamor_unbuilt \"\")\n")
foreach(target IN LISTS _pamor_binaries)
  string(APPEND _pamor_check "if(NOT EXISTS \"$<TARGET_FILE:${target}>\")\n  list(APPEND _pamor_unbuilt \"$<TARGET_FILE:${target}>\")\nendif()\n")
endforeach()
string(APPEND _pamor_check "if(_pamor_unbuilt)
  list(JOIN _pamor_unbuilt \"\\n  \" _pamor_unbuilt)
  message(FATAL_ERROR \"pamor: not built yet, so nothing was installed:\\n  \${_pamor_unbuilt}\\n\"
    \"Build first: cmake --build ${CMAKE_BINARY_DIR}, then cmake --install ${CMAKE_BINARY_DIR}\")
endif()
")
if(CMAKE_CONFIGURATION_TYPES)
  file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/pamor_install_check-$<CONFIG>.cmake" CONTENT "${_pamor_check}")
else()
  file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/pamor_install_check.cmake" CONTENT "${_pamor_check}")
endif()

message(STATUS "pamor ${PROJECT_VERSION}: plugins [${PAMOR_ENABLED_PLUGINS}], components [core;${PAMOR_BUILT_COMPONENTS}]")
