# Test helpers shared by tests/ and the plugins' tests (included by the top-level CMakeLists.txt
# before the plugins when PAMOR_BUILD_TESTS is on).
#
#   pamor_add_test(<name> <sources...> [LIBRARIES <targets...>])
#       a GoogleTest executable against pamor::core (plus LIBRARIES), each test case registered
#       with ctest (gtest_discover_tests)
#   pamor_add_python_test(NAME <name> [MODULES <modules...>] COMMAND <command...> [WORKING_DIRECTORY <dir>])
#       a test run by PAMOR_PYTHON; where that Python is missing or cannot import MODULES, the test
#       is still registered and reports itself skipped, naming what is missing
#   pamor_python_missing(<out-var> [<modules...>])
#       empty when PAMOR_PYTHON runs and imports every module, else the reason it does not
#   pamor_add_skipped_test(<name> <reason>)
#       a test that only prints the reason and reports itself skipped (ctest: "Skipped")
include_guard(GLOBAL)

if(CMAKE_CROSSCOMPILING)
  # The host's GoogleTest libraries are for the host: a cross build (the Jetson's, run under qemu
  # by scripts/cross-check.sh) compiles Debian's GoogleTest sources (package googletest) instead.
  set(PAMOR_GTEST_SOURCE_DIR "/usr/src/googletest" CACHE PATH "GoogleTest sources for cross builds")
  if(NOT EXISTS "${PAMOR_GTEST_SOURCE_DIR}/CMakeLists.txt")
    message(FATAL_ERROR "cross-compiled tests need GoogleTest's sources in PAMOR_GTEST_SOURCE_DIR (apt-get install googletest)")
  endif()
  set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  add_subdirectory("${PAMOR_GTEST_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/googletest" EXCLUDE_FROM_ALL)
  add_library(GTest::gtest_main ALIAS gtest_main)
else()
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

set(PAMOR_TEST_DATA_DIR "${PROJECT_SOURCE_DIR}/tests/data")
# Tests that use a network run through this: a private network namespace with only lo, set up for
# multicast, so that nothing they send can leave the host (exit 77, a skip, where none can be made).
set(PAMOR_NETNS "${PROJECT_SOURCE_DIR}/scripts/netns.sh")

# The Python with the PyTorch reference's dependencies (Debian's python3-torch, python3-numpy).
set(PAMOR_PYTHON "/usr/bin/python3" CACHE FILEPATH
  "Python for the Python-backed tests (the PyTorch reference: needs torch and numpy)")
# The modules most Python-backed tests import (the training package, training/pamor_train).
set(PAMOR_PYTHON_REFERENCE_MODULES numpy torch)

function(pamor_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "LIBRARIES")
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE pamor::core ${ARG_LIBRARIES} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    PAMOR_ASSETS_DIR="${PAMOR_ASSETS_DIR}" PAMOR_TEST_DATA_DIR="${PAMOR_TEST_DATA_DIR}")
  pamor_target_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

function(pamor_python_missing out)
  if(NOT PAMOR_PYTHON OR NOT EXISTS "${PAMOR_PYTHON}" OR IS_DIRECTORY "${PAMOR_PYTHON}")
    set(${out} "PAMOR_PYTHON (${PAMOR_PYTHON}) does not exist" PARENT_SCOPE)
    return()
  endif()
  set(missing "")
  foreach(module IN LISTS ARGN)
    # Each import is tried once per configure run (torch takes seconds to import).
    get_property(tried GLOBAL PROPERTY _pamor_python_import_${module} SET)
    if(NOT tried)
      execute_process(COMMAND "${PAMOR_PYTHON}" -c "import ${module}" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
      set_property(GLOBAL PROPERTY _pamor_python_import_${module} "${rc}")
    endif()
    get_property(rc GLOBAL PROPERTY _pamor_python_import_${module})
    if(NOT rc STREQUAL "0")
      list(APPEND missing ${module})
    endif()
  endforeach()
  if(missing)
    list(JOIN missing ", " missing)
    set(${out} "${PAMOR_PYTHON} cannot import ${missing}" PARENT_SCOPE)
  else()
    set(${out} "" PARENT_SCOPE)
  endif()
endfunction()

function(pamor_add_skipped_test name reason)
  add_test(NAME ${name} COMMAND sh -c "echo \"$0\"; exit 77" "${name}: skipped: ${reason}")
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
endfunction()

function(pamor_add_python_test)
  cmake_parse_arguments(PARSE_ARGV 0 ARG "" "NAME;WORKING_DIRECTORY" "MODULES;COMMAND")
  if(NOT ARG_NAME OR NOT ARG_COMMAND)
    message(FATAL_ERROR "pamor_add_python_test: NAME and COMMAND are required")
  endif()
  pamor_python_missing(why ${ARG_MODULES})
  if(why)
    pamor_add_skipped_test(${ARG_NAME} "${why} (set -DPAMOR_PYTHON=<python> to one that can)")
    return()
  endif()
  if(ARG_WORKING_DIRECTORY)
    add_test(NAME ${ARG_NAME} COMMAND ${ARG_COMMAND} WORKING_DIRECTORY "${ARG_WORKING_DIRECTORY}")
  else()
    add_test(NAME ${ARG_NAME} COMMAND ${ARG_COMMAND})
  endif()
endfunction()

# Say once, at configure time, which Python the Python-backed tests use, or why they are skipped.
pamor_python_missing(_pamor_python_why ${PAMOR_PYTHON_REFERENCE_MODULES})
if(_pamor_python_why)
  message(STATUS "pamor: Python-backed tests are registered as skipped: ${_pamor_python_why} "
                 "(apt-get install python3-torch python3-numpy, or -DPAMOR_PYTHON=<python>)")
else()
  execute_process(COMMAND "${PAMOR_PYTHON}" -c "import platform; print(platform.python_version())"
    OUTPUT_VARIABLE _pamor_python_version OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  message(STATUS "pamor: Python-backed tests run with ${PAMOR_PYTHON} (Python ${_pamor_python_version}, with numpy and torch)")
endif()
unset(_pamor_python_why)
