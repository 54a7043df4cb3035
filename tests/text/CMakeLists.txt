pamor_add_test(test_text test_tokenizer.cpp test_text_clean.cpp)
