# The PyTorch reference's own tests (training/tests, unittest), run by ctest like every other test.
pamor_add_python_test(NAME training_unittests MODULES ${PAMOR_PYTHON_REFERENCE_MODULES}
  COMMAND ${PAMOR_PYTHON} -m unittest discover -s tests
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/training)
set_tests_properties(training_unittests PROPERTIES TIMEOUT 600 ENVIRONMENT "OMP_NUM_THREADS=1;PYTHONDONTWRITEBYTECODE=1")
