# Installs the package into a scratch prefix and builds a tiny project against it with
# find_package(pamor), as an integrator would.
add_test(NAME install_and_find_package
  COMMAND ${CMAKE_COMMAND}
    -DPAMOR_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DGENERATOR=${CMAKE_GENERATOR}
    -DWITH_MUJOCO=$<TARGET_EXISTS:pamor_mujoco>
    -DWITH_MUJOCO_RENDER=$<TARGET_EXISTS:pamor_mujoco_render>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
