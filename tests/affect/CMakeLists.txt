pamor_add_test(test_affect test_cues.cpp test_va_stats.cpp test_va_labeller.cpp test_va_reference.cpp)
# data/va_reference.json is written by make_va_reference.py (NumPy), an independent implementation.
target_compile_definitions(test_affect PRIVATE PAMOR_AFFECT_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
