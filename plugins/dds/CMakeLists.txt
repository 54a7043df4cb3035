# pamor::dds: CycloneDDS transport speaking the G1's unitree_hg LowCmd_/LowState_ (planned).
# Needs cyclonedds-dev (Debian 12: 0.10.2, the version unitree_sdk2 uses).
find_package(CycloneDDS QUIET)
if(NOT CycloneDDS_FOUND)
  message(STATUS "pamor: plugin 'dds' skipped: CycloneDDS not found (apt-get install cyclonedds-dev)")
  return()
endif()
message(STATUS "pamor: plugin 'dds': CycloneDDS ${CycloneDDS_VERSION} found, but the transport is not implemented yet; nothing to build")
