pamor_add_test(test_kinematics test_kinematics.cpp)

pamor_add_test(test_ground_contact test_ground_contact.cpp)
target_compile_definitions(test_ground_contact PRIVATE PAMOR_TRAINING_DIR="${PROJECT_SOURCE_DIR}/training"
  PAMOR_KINEMATICS_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# The Python reference's sole points (numpy, torch): without them the test case reports itself
# skipped and says why.
pamor_python_missing(_why ${PAMOR_PYTHON_REFERENCE_MODULES})
if(_why)
  target_compile_definitions(test_ground_contact PRIVATE PAMOR_PYTHON_MISSING="${_why}")
else()
  target_compile_definitions(test_ground_contact PRIVATE PAMOR_PYTHON="${PAMOR_PYTHON}")
endif()

pamor_add_test(test_stance_foot test_stance_foot.cpp)
