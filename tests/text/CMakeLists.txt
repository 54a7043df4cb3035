pamor_add_test(test_text test_tokenizer.cpp test_text_clean.cpp)
target_compile_definitions(test_text PRIVATE PAMOR_TEXT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# Random prompts: the Python reference's rows piped into the C++ tokenizer (fuzz_reference.py).
add_executable(text_fuzz_compare fuzz_compare.cpp)
target_link_libraries(text_fuzz_compare PRIVATE pamor::core)
pamor_target_warnings(text_fuzz_compare)

# The committed merges, tables and golden ids are what their Python sources make today
# (exit code 77 = skipped where python3-regex / numpy, or the tables' Python version, are missing;
# without PAMOR_PYTHON at all, registered as skipped).
pamor_add_python_test(NAME text_merges_up_to_date
  COMMAND ${PAMOR_PYTHON} ${PROJECT_SOURCE_DIR}/tools/make_clip_merges.py --check)
pamor_add_python_test(NAME text_token_golden_up_to_date
  COMMAND ${PAMOR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/make_token_golden.py --check)
pamor_add_python_test(NAME text_unicode_tables_up_to_date
  COMMAND ${PAMOR_PYTHON} ${PROJECT_SOURCE_DIR}/tools/gen_unicode_tables.py --check)
pamor_add_python_test(NAME text_fuzz_against_reference
  COMMAND ${PAMOR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_reference.py $<TARGET_FILE:text_fuzz_compare> 3000 1)
set_tests_properties(text_fuzz_against_reference text_merges_up_to_date text_token_golden_up_to_date text_unicode_tables_up_to_date
  PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
