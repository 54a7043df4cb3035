# pamor::mujoco: the G1 in MuJoCo (kinematic replay; simulation and rendering build on it).
include(PamorFindMujoco)
if(NOT mujoco_FOUND)
  message(STATUS "pamor: plugin 'mujoco' skipped: MuJoCo not found (apt-get install libmujoco-dev)")
  return()
endif()

add_library(pamor_mujoco src/kinematic_model.cpp src/plausibility.cpp)
add_library(pamor::mujoco ALIAS pamor_mujoco)
set_target_properties(pamor_mujoco PROPERTIES EXPORT_NAME mujoco)
target_include_directories(pamor_mujoco PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pamor_mujoco PUBLIC pamor::core mujoco::mujoco)
pamor_target_warnings(pamor_mujoco)
install(DIRECTORY include/pamor DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS pamor_mujoco EXPORT pamorMujocoTargets)
install(EXPORT pamorMujocoTargets NAMESPACE pamor:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pamor)

list(APPEND PAMOR_ENABLED_PLUGINS mujoco)
set(PAMOR_ENABLED_PLUGINS "${PAMOR_ENABLED_PLUGINS}" PARENT_SCOPE)

if(PAMOR_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_executable(test_mujoco_kinematics tests/test_fk_vs_mujoco.cpp)
  target_link_libraries(test_mujoco_kinematics PRIVATE pamor::mujoco GTest::gtest_main)
  target_compile_definitions(test_mujoco_kinematics PRIVATE PAMOR_ASSETS_DIR="${PAMOR_ASSETS_DIR}")
  pamor_target_warnings(test_mujoco_kinematics)
  include(GoogleTest)
  gtest_discover_tests(test_mujoco_kinematics)
endif()
