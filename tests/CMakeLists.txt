# Core tests (GoogleTest). Each topic lives in its own folder with its own CMakeLists.txt and adds
# its executables with pamor_add_test(), its Python-backed tests with pamor_add_python_test()
# (cmake/PamorTesting.cmake, included by the top level; PAMOR_PYTHON names the Python).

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
