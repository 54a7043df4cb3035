# The lcm component's dependency, for the installed pamorConfig.cmake: liblcm (header and library).
# Sets _pamor_comp_missing when it is not found.
include(${CMAKE_CURRENT_LIST_DIR}/PamorFindLcm.cmake)
if(NOT PAMOR_LCM_FOUND)
  set(_pamor_comp_missing "LCM was not found (apt-get install liblcm-dev)")
  return()
endif()
