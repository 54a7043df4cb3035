pamor_add_test(test_kinematics test_kinematics.cpp)

pamor_add_test(test_ground_contact test_ground_contact.cpp)
target_compile_definitions(test_ground_contact PRIVATE PAMOR_TRAINING_DIR="${PROJECT_SOURCE_DIR}/training"
  PAMOR_KINEMATICS_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
if(PAMOR_PYTHON)
  target_compile_definitions(test_ground_contact PRIVATE PAMOR_PYTHON="${PAMOR_PYTHON}")
endif()
