pamor_add_test(test_affect test_cues.cpp test_va_stats.cpp test_va_labeller.cpp)
