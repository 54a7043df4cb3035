# Core tests (GoogleTest). Each topic lives in its own folder with its own CMakeLists.txt and adds
# its executables with pamor_add_test().
find_package(GTest REQUIRED)
include(GoogleTest)

set(PAMOR_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
find_program(PAMOR_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)

# pamor_add_test(<name> <sources...>): a gtest executable against pamor::core, registered with ctest.
function(pamor_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE pamor::core GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    PAMOR_ASSETS_DIR="${PAMOR_ASSETS_DIR}" PAMOR_TEST_DATA_DIR="${PAMOR_TEST_DATA_DIR}")
  pamor_target_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# PAMOR_TEST_TOPICS (e.g. "motion;nn") limits the build to some topic folders while working.
set(PAMOR_TEST_TOPICS "" CACHE STRING "Test topic folders to build (empty: all)")
file(GLOB _pamor_test_dirs LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(dir IN LISTS _pamor_test_dirs)
  get_filename_component(_topic "${dir}" NAME)
  if(PAMOR_TEST_TOPICS AND NOT _topic IN_LIST PAMOR_TEST_TOPICS)
    continue()
  endif()
  if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/CMakeLists.txt")
    add_subdirectory("${dir}")
  endif()
endforeach()
