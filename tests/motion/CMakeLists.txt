pamor_add_test(test_motion test_motion_csv.cpp test_resample.cpp test_features.cpp test_boundary_blend.cpp)
