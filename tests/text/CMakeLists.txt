pamor_add_test(test_text test_tokenizer.cpp test_text_clean.cpp)

# The committed merges, tables and golden ids are what their Python sources make today
# (exit code 77 = skipped where python3-regex / numpy, or the tables' Python version, are missing).
if(PAMOR_PYTHON)
  add_test(NAME text_merges_up_to_date
    COMMAND ${PAMOR_PYTHON} ${PROJECT_SOURCE_DIR}/tools/make_clip_merges.py --check)
  add_test(NAME text_token_golden_up_to_date
    COMMAND ${PAMOR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/make_token_golden.py --check)
  add_test(NAME text_unicode_tables_up_to_date
    COMMAND ${PAMOR_PYTHON} ${PROJECT_SOURCE_DIR}/tools/gen_unicode_tables.py --check)
  set_tests_properties(text_merges_up_to_date text_token_golden_up_to_date text_unicode_tables_up_to_date
    PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endif()
