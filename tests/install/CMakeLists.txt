# Builds and installs the package from the source tree with exactly the commands README.md gives
# (in a scratch build folder and prefix), then builds tiny projects against it with
# find_package(pamor), as an integrator would, and checks that a missing component is refused
# with its reason. Its fresh build compiles the libraries again: minutes.
add_test(NAME install_and_find_package
  COMMAND ${CMAKE_COMMAND}
    -DPAMOR_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DREADME=${PROJECT_SOURCE_DIR}/README.md
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DGENERATOR=${CMAKE_GENERATOR}
    -DMODEL_DIR=${PROJECT_SOURCE_DIR}/weights/pamor-small
    -DWITH_MUJOCO=$<TARGET_EXISTS:pamor_mujoco>
    -DWITH_MUJOCO_RENDER=$<TARGET_EXISTS:pamor_mujoco_render>
    -DWITH_LCM=$<TARGET_EXISTS:pamor_lcm>
    -DWITH_DDS=$<TARGET_EXISTS:pamor_dds>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set_tests_properties(install_and_find_package PROPERTIES TIMEOUT 3600)
