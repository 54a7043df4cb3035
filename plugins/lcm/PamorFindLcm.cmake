# Finds LCM (liblcm-dev) and defines the imported target pamor_deps::lcm. Debian ships no CMake
# config for LCM and its lcm.pc requires glib-2.0, so pkg-config cannot be used: the header and the
# library are found directly. Sets PAMOR_LCM_FOUND, and PAMOR_LCM_GEN to lcm-gen where present
# (the build needs it; the installed package does not). Used by plugins/lcm and by the installed
# pamor package (docs/lcm.md).
include_guard(GLOBAL)
find_path(PAMOR_LCM_INCLUDE_DIR lcm/lcm-cpp.hpp)
find_library(PAMOR_LCM_LIBRARY lcm)
find_program(PAMOR_LCM_GEN lcm-gen)
set(PAMOR_LCM_FOUND FALSE)
if(PAMOR_LCM_INCLUDE_DIR AND PAMOR_LCM_LIBRARY)
  set(PAMOR_LCM_FOUND TRUE)
  if(NOT TARGET pamor_deps::lcm)
    add_library(pamor_deps::lcm INTERFACE IMPORTED)
    set_target_properties(pamor_deps::lcm PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${PAMOR_LCM_INCLUDE_DIR}"
      INTERFACE_LINK_LIBRARIES "${PAMOR_LCM_LIBRARY}")
  endif()
endif()
