# The PyTorch reference's own tests (training/tests, unittest), run by ctest like every other test.
pamor_add_python_test(NAME training_unittests MODULES ${PAMOR_PYTHON_REFERENCE_MODULES}
  COMMAND ${PAMOR_PYTHON} -m unittest discover -s tests
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/training)
set_tests_properties(training_unittests PROPERTIES TIMEOUT 600 ENVIRONMENT "OMP_NUM_THREADS=1;PYTHONDONTWRITEBYTECODE=1")

# The text-to-motion metrics command end to end (docs/evaluation.md): the shipped model through the
# pamor tool, scored by the shipped evaluator, on a synthetic corpus.
if(TARGET pamor)
  pamor_add_python_test(NAME metrics_command MODULES ${PAMOR_PYTHON_REFERENCE_MODULES} matplotlib
    COMMAND ${PAMOR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_metrics_command.py $<TARGET_FILE:pamor> ${PROJECT_SOURCE_DIR}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/training)
  set_tests_properties(metrics_command PROPERTIES TIMEOUT 600 ENVIRONMENT "OMP_NUM_THREADS=1;PYTHONDONTWRITEBYTECODE=1")
else()
  pamor_add_skipped_test(metrics_command "needs the pamor tool (PAMOR_BUILD_TOOLS=ON)")
endif()
