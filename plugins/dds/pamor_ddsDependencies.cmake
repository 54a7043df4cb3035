# The dds component's dependency, for the installed pamorConfig.cmake: CycloneDDS's C library
# (CycloneDDS::ddsc). Sets _pamor_comp_missing when it is not found.
find_package(CycloneDDS QUIET)
if(NOT CycloneDDS_FOUND)
  set(_pamor_comp_missing "CycloneDDS was not found (apt-get install cyclonedds-dev)")
  return()
endif()
