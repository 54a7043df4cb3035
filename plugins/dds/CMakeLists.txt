# pamor::dds: CycloneDDS transport speaking the G1's unitree_hg LowCmd_/LowState_ (planned).
# Needs cyclonedds-dev (Debian 12: 0.10.2, the version unitree_sdk2 uses). Once written, the whole
# plugin is:
#   pamor_add_plugin(dds SOURCES src/<...>.cpp DEPENDS CycloneDDS::ddsc TESTS tests/test_<...>.cpp)
find_package(CycloneDDS QUIET)
if(NOT CycloneDDS_FOUND)
  pamor_skip_plugin(dds "CycloneDDS not found (apt-get install cyclonedds-dev)")
  return()
endif()
pamor_skip_plugin(dds "CycloneDDS ${CycloneDDS_VERSION} found, but the transport is not implemented yet: nothing to build")
