# find_package(mujoco) plus a fix for Debian 12's package, whose target names /usr/include/libqhull_r/
# (only libqhull-dev provides it, and MuJoCo's public headers do not need it): keep only the
# include folders that exist.
find_package(mujoco QUIET)
if(mujoco_FOUND AND TARGET mujoco::mujoco)
  get_target_property(_pamor_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  set(_pamor_mj_inc_existing "")
  foreach(dir IN LISTS _pamor_mj_inc)
    if(EXISTS "${dir}")
      list(APPEND _pamor_mj_inc_existing "${dir}")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_pamor_mj_inc_existing}")
endif()
