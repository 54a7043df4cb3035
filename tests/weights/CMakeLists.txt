# The safetensors loader: hand-checked reading, every malformed-file error, random damage (fuzz).
pamor_add_test(test_safetensors test_safetensors.cpp)
target_compile_definitions(test_safetensors PRIVATE PAMOR_WEIGHTS_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
