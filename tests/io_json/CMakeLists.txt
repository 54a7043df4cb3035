pamor_add_test(test_io_json test_json.cpp)
