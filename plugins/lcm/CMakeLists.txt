# pamor::lcm: LCM transport for generated motion (planned). Needs liblcm-dev (pkg-config `lcm`).
# Once written, the whole plugin is:
#   pamor_add_plugin(lcm SOURCES src/<...>.cpp DEPENDS PkgConfig::LCM TESTS tests/test_<...>.cpp)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(LCM QUIET lcm)
endif()
if(NOT LCM_FOUND)
  pamor_skip_plugin(lcm "LCM not found (apt-get install liblcm-dev)")
  return()
endif()
pamor_skip_plugin(lcm "LCM ${LCM_VERSION} found, but the transport is not implemented yet: nothing to build")
