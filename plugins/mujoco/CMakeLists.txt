# pamor::mujoco: the G1 in MuJoCo (kinematic replay; simulation and rendering build on it).
include(PamorFindMujoco)
if(NOT mujoco_FOUND)
  pamor_skip_plugin(mujoco "MuJoCo not found (apt-get install libmujoco-dev)")
  return()
endif()

# pamor::mujoco_render: offscreen rendering and PNG files, only where a GL back end and libpng exist.
include(PamorFindOffscreenGL)
find_package(PNG QUIET)
set(PAMOR_MUJOCO_RENDER_GL "")
if(PAMOR_OFFSCREEN_GL AND TARGET PNG::PNG)
  set(PAMOR_MUJOCO_RENDER_GL ${PAMOR_OFFSCREEN_GL})
endif()
# What the installed package needs before it can define the component's targets.
configure_file(pamor_mujocoDependencies.cmake.in pamor_mujocoDependencies.cmake @ONLY)

pamor_add_plugin(mujoco
  SOURCES src/kinematic_model.cpp src/plausibility.cpp src/physics_g1.cpp
  DEPENDS mujoco::mujoco
  PACKAGE_DEPENDENCIES ${CMAKE_CURRENT_BINARY_DIR}/pamor_mujocoDependencies.cmake
  TESTS tests/test_fk_vs_mujoco.cpp tests/test_plausibility.cpp tests/test_physics_g1.cpp)

if(PAMOR_MUJOCO_RENDER_GL)
  pamor_add_plugin_library(mujoco mujoco_render
    SOURCES src/offscreen_renderer.cpp src/image.cpp
    DEPENDS pamor::mujoco
    PRIVATE_DEPENDS PNG::PNG pamor_deps::offscreen_gl)
  message(STATUS "pamor: MuJoCo renderer with ${PAMOR_OFFSCREEN_GL} and libpng")
else()
  message(STATUS "pamor: MuJoCo renderer skipped: needs EGL (libegl-dev libegl-mesa0 libgl1-mesa-dri) or OSMesa "
                 "(libosmesa6-dev), and libpng-dev")
endif()

if(PAMOR_BUILD_TESTS)
  if(TARGET pamor_mujoco_render)
    pamor_add_test(test_mujoco_render tests/test_render.cpp LIBRARIES pamor::mujoco_render)
  endif()
  # pamor check / render: the tool is defined after the plugins, so refer to it by generator expression.
  if(PAMOR_BUILD_TOOLS)
    pamor_add_test(test_mujoco_cli tests/test_cli_mujoco.cpp LIBRARIES pamor::mujoco)
    target_compile_definitions(test_mujoco_cli PRIVATE PAMOR_EXE="$<TARGET_FILE:pamor>"
                               PAMOR_SHIPPED_MODEL="${PROJECT_SOURCE_DIR}/weights/pamor-small")
    if(TARGET pamor_mujoco_render)
      target_link_libraries(test_mujoco_cli PRIVATE pamor::mujoco_render)
      target_compile_definitions(test_mujoco_cli PRIVATE PAMOR_TEST_RENDER=1)
    endif()
    add_dependencies(test_mujoco_cli pamor)
  endif()
endif()
