# The web component's dependencies, for the installed pamorConfig.cmake: threads (Boost.Beast is
# compiled into the library, so its users need no Boost). Sets _pamor_comp_missing when not found.
include(CMakeFindDependencyMacro)
find_package(Threads)
if(NOT Threads_FOUND)
  set(_pamor_comp_missing "no threads library")
  return()
endif()
