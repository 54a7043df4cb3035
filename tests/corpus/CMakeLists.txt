# The corpus builder end to end on the vendored clips: a miniature of the real build
# (training/pamor_train/corpus), checked against the pamor tool's own outputs.
if(NOT TARGET pamor)
  pamor_add_skipped_test(corpus_build_miniature "needs the pamor tool (PAMOR_BUILD_TOOLS=ON)")
  return()
endif()
set(_mujoco_arg "")
if(NOT TARGET pamor::mujoco)
  set(_mujoco_arg "--skip-mujoco-check")
endif()
pamor_add_python_test(NAME corpus_build_miniature MODULES ${PAMOR_PYTHON_REFERENCE_MODULES}
  COMMAND ${PAMOR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_corpus_build.py $<TARGET_FILE:pamor> ${PAMOR_ASSETS_DIR} ${_mujoco_arg}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/training)
set_tests_properties(corpus_build_miniature PROPERTIES TIMEOUT 900 ENVIRONMENT "OMP_NUM_THREADS=1;PYTHONDONTWRITEBYTECODE=1")
