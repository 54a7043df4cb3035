# The layer order of include/pamor/ (cmake/PamorLayers.cmake): every header includes only its own
# folder and lower layers, no plugin headers and no other folder's detail/ headers. Plain CMake
# scripts: nothing to build, nothing to install.
add_test(NAME layering
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}/include -DLAYERS=${PROJECT_SOURCE_DIR}/cmake/PamorLayers.cmake
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)

# The checker itself, on fixtures/upward/: a tree with one violation of each rule (and two allowed
# includes), which it must reject, naming file, line and include.
add_test(NAME layering_rejects_violations
  COMMAND ${CMAKE_COMMAND} -DCHECKER=${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake
          -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/upward -DLAYERS=${PROJECT_SOURCE_DIR}/cmake/PamorLayers.cmake
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_violations.cmake)
