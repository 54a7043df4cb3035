# The C++ networks and sampler against the PyTorch reference: golden vectors are produced by
# training/pamor_train/golden.py at test time (a ctest fixture), from randomly initialised models in
# which every parameter has its own values, then compared block by block and over a rollout.
set(golden_dir ${CMAKE_CURRENT_BINARY_DIR}/golden)
set(shipped_small ${PROJECT_SOURCE_DIR}/weights/pamor-small)
if(TARGET pamor)
  add_test(NAME weights_small_selftest COMMAND pamor info --model ${shipped_small} --selftest)
endif()

# The compiled preset sizes (pamor/model/architecture.hpp) against the PyTorch reference's presets
# (training/pamor_train/config.py): print_presets writes them as JSON, check_presets.py compares.
add_executable(print_presets print_presets.cpp)
target_link_libraries(print_presets PRIVATE pamor::core)
pamor_target_warnings(print_presets)
pamor_add_python_test(NAME model_presets_match_config  # standard library only
  COMMAND ${PAMOR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_presets.py $<TARGET_FILE:print_presets>)
set_tests_properties(model_presets_match_config PROPERTIES TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# The names a manifest may give its components, on a folder the test makes (no PyTorch).
pamor_add_test(test_model_folder test_model_folder.cpp)

# Everything below needs the PyTorch reference (its golden vectors, or it runs it): without it,
# each test is registered as skipped, with the reason.
pamor_python_missing(_why ${PAMOR_PYTHON_REFERENCE_MODULES})
if(_why)
  foreach(test model_golden_tiny model_golden_small model_golden_tiny_compact model_golden_paper_step model_golden_clip
               test_model_parity test_generator test_precision test_precision_portable model_selftest_tiny
               test_generate_cli weights_small_reference)
    pamor_add_skipped_test(${test} "${_why}: needs the PyTorch reference (-DPAMOR_PYTHON=<python>)")
  endforeach()
  return()
endif()

foreach(preset tiny small)
  add_test(NAME model_golden_${preset}
    COMMAND ${PAMOR_PYTHON} -m pamor_train.golden --preset ${preset} --random-seed 5
      --model-out ${golden_dir}/${preset} --out ${golden_dir}/${preset}-golden.safetensors
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/training)
  set_tests_properties(model_golden_${preset} PROPERTIES FIXTURES_SETUP model_golden
    ENVIRONMENT "OMP_NUM_THREADS=1;PYTHONDONTWRITEBYTECODE=1" TIMEOUT 600)
endforeach()

# The tiny preset with a compact text vocabulary (token_map), as the shipped small model has.
add_test(NAME model_golden_tiny_compact
  COMMAND ${PAMOR_PYTHON} -m pamor_train.golden --preset tiny --random-seed 6 --compact-text
    --model-out ${golden_dir}/tiny-compact --out ${golden_dir}/tiny-compact-golden.safetensors
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/training)
set_tests_properties(model_golden_tiny_compact PROPERTIES FIXTURES_SETUP model_golden
  ENVIRONMENT "OMP_NUM_THREADS=1;PYTHONDONTWRITEBYTECODE=1" TIMEOUT 600)

# The paper preset, for one composed denoising step (three 17.8 M-parameter priors).
add_test(NAME model_golden_paper_step
  COMMAND ${PAMOR_PYTHON} -m pamor_train.golden_step --preset paper --out-dir ${golden_dir}/paper-step
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/training)
set_tests_properties(model_golden_paper_step PROPERTIES FIXTURES_SETUP model_golden
  ENVIRONMENT "OMP_NUM_THREADS=1;PYTHONDONTWRITEBYTECODE=1" TIMEOUT 600)

# A full-size CLIP ViT-B/32 text tower through the real-weights converter.
add_test(NAME model_golden_clip
  COMMAND ${PAMOR_PYTHON} -m pamor_train.golden_clip --out-dir ${golden_dir}/clip
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/training)
set_tests_properties(model_golden_clip PROPERTIES FIXTURES_SETUP model_golden
  ENVIRONMENT "OMP_NUM_THREADS=1;PYTHONDONTWRITEBYTECODE=1" TIMEOUT 600)

add_executable(test_model_parity test_model_parity.cpp)
target_link_libraries(test_model_parity PRIVATE pamor::core GTest::gtest_main)
target_compile_definitions(test_model_parity PRIVATE PAMOR_GOLDEN_DIR="${golden_dir}" PAMOR_ASSETS_DIR="${PAMOR_ASSETS_DIR}")
pamor_target_warnings(test_model_parity)
pamor_target_simd(test_model_parity)
gtest_discover_tests(test_model_parity DISCOVERY_TIMEOUT 60
  PROPERTIES FIXTURES_REQUIRED model_golden)

add_executable(test_generator test_generator.cpp)
target_link_libraries(test_generator PRIVATE pamor::core GTest::gtest_main)
target_compile_definitions(test_generator PRIVATE PAMOR_GOLDEN_DIR="${golden_dir}" PAMOR_ASSETS_DIR="${PAMOR_ASSETS_DIR}"
  PAMOR_SHIPPED_MODEL="${shipped_small}")
pamor_target_warnings(test_generator)
pamor_target_simd(test_generator)
gtest_discover_tests(test_generator DISCOVERY_TIMEOUT 60 PROPERTIES FIXTURES_REQUIRED model_golden)

# test_precision runs the kernels linear_forward picks (on AVX512-BF16 / VNNI: inputs rounded to
# bf16 / quantised to int8 as well); test_precision_portable the portable kernel, which rounds only
# the weights, so one run reports what each costs.
foreach(variant test_precision test_precision_portable)
  add_executable(${variant} test_precision.cpp)
  target_link_libraries(${variant} PRIVATE pamor::core GTest::gtest_main)
  target_include_directories(${variant} PRIVATE ${PROJECT_SOURCE_DIR}/tools/pamor)
  target_compile_definitions(${variant} PRIVATE PAMOR_GOLDEN_DIR="${golden_dir}" PAMOR_ASSETS_DIR="${PAMOR_ASSETS_DIR}")
  pamor_target_warnings(${variant})
  pamor_target_simd(${variant})
  set(_prefix "")
  if(variant STREQUAL "test_precision_portable")
    set(_prefix "portable.")
  endif()
  gtest_discover_tests(${variant} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${_prefix}" PROPERTIES FIXTURES_REQUIRED model_golden)
endforeach()
target_compile_definitions(test_precision_portable PRIVATE PAMOR_NN_PORTABLE_ONLY)

# `pamor generate` and `pamor info` on the tiny random model of the golden fixture (a copy of it
# with self-test vectors for info --selftest).
add_test(NAME model_selftest_tiny
  COMMAND sh -c "rm -rf '${golden_dir}/tiny-selftest' && cp -r '${golden_dir}/tiny' '${golden_dir}/tiny-selftest' && '${PAMOR_PYTHON}' -m pamor_train.golden --model '${golden_dir}/tiny-selftest' --selftest"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/training)
set_tests_properties(model_selftest_tiny PROPERTIES FIXTURES_REQUIRED model_golden FIXTURES_SETUP model_selftest
  ENVIRONMENT "OMP_NUM_THREADS=1;PYTHONDONTWRITEBYTECODE=1" TIMEOUT 600)
if(TARGET pamor)
  add_executable(test_generate_cli test_generate_cli.cpp)
  target_link_libraries(test_generate_cli PRIVATE pamor::core GTest::gtest_main)
  target_compile_definitions(test_generate_cli PRIVATE PAMOR_GOLDEN_DIR="${golden_dir}" PAMOR_EXE="$<TARGET_FILE:pamor>"
    PAMOR_SHIPPED_MODEL="${PROJECT_SOURCE_DIR}/weights/pamor-small")
  pamor_target_warnings(test_generate_cli)
  add_dependencies(test_generate_cli pamor)
  gtest_discover_tests(test_generate_cli DISCOVERY_TIMEOUT 60 PROPERTIES FIXTURES_REQUIRED model_selftest)  # which itself requires model_golden
endif()

# The shipped trained weights (weights/pamor-small): the stored self-test vectors are recomputed by
# the PyTorch reference from the folder's weights (so they are PyTorch's output for exactly these
# weights), and the C++ core reproduces them (`pamor info --selftest`: prompt embeddings and a
# 3-primitive rollout with injected noise).
add_test(NAME weights_small_reference
  COMMAND ${PAMOR_PYTHON} -m pamor_train.golden --model ${shipped_small} --check-selftest
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/training)
set_tests_properties(weights_small_reference PROPERTIES
  ENVIRONMENT "OMP_NUM_THREADS=1;PYTHONDONTWRITEBYTECODE=1" TIMEOUT 600)
