# xsimd for the core.
#
# Debian 12's libxsimd-dev 8.1 exports a target that links a library named `xtl`, which Debian
# does not ship; linking then fails with "cannot find -lxtl". xsimd needs nothing from xtl, so an
# empty interface target of that name satisfies it. Harmless where a real xtl exists.
#
# Cross-compiling (cmake/aarch64-toolchain.cmake), xsimd's target would put the host's /usr/include
# on the include path, mixing x86 system headers into an aarch64 build; instead the headers are
# reached through a folder that holds only a link to them.
if(TARGET xsimd)
  return()
endif()
if(CMAKE_CROSSCOMPILING)
  find_path(PAMOR_XSIMD_INCLUDE_DIR xsimd/xsimd.hpp PATHS /usr/include /usr/local/include NO_CMAKE_FIND_ROOT_PATH)
  if(NOT PAMOR_XSIMD_INCLUDE_DIR)
    message(FATAL_ERROR "pamor: xsimd headers not found (apt-get install libxsimd-dev)")
  endif()
  set(_pamor_xsimd_links "${CMAKE_BINARY_DIR}/pamor-cross-include")
  file(MAKE_DIRECTORY "${_pamor_xsimd_links}")
  if(NOT EXISTS "${_pamor_xsimd_links}/xsimd")
    file(CREATE_LINK "${PAMOR_XSIMD_INCLUDE_DIR}/xsimd" "${_pamor_xsimd_links}/xsimd" SYMBOLIC)
  endif()
  add_library(xsimd INTERFACE IMPORTED)
  set_target_properties(xsimd PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_pamor_xsimd_links}")
  return()
endif()
if(NOT TARGET xtl)
  add_library(xtl INTERFACE IMPORTED)
endif()
find_package(xsimd 8 REQUIRED)
