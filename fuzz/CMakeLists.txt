# Fuzz harnesses, one fuzz_<target>.cpp per parser or decoder, each defining LLVMFuzzerTestOneInput.
# The same source is built two ways:
#   PAMOR_BUILD_FUZZERS=ON (Clang): fuzz_<target>, a libFuzzer program (scripts/fuzz.sh runs them);
#   PAMOR_BUILD_TESTS=ON (any compiler, the build's sanitizers): fuzz_replay_<target>, the harness
#     with replay_main.cpp, registered with ctest as fuzz_replay_<target>: every file of
#     corpus/<target>/ and regressions/<target>/ once. They count as the test topic "fuzz": a build
#     limited by PAMOR_TEST_TOPICS to other topics leaves them out.
# Harnesses of a plugin's decoders are added only where that plugin is built (PAMOR_WITH_<PLUGIN>).

set(PAMOR_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(PAMOR_FUZZ_REPLAY OFF)
if(PAMOR_BUILD_TESTS AND (NOT PAMOR_TEST_TOPICS OR "fuzz" IN_LIST PAMOR_TEST_TOPICS))
  set(PAMOR_FUZZ_REPLAY ON)
endif()

function(pamor_add_fuzz_target name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "LIBRARIES;INCLUDES;DEFINITIONS")
  set(variants "")
  if(PAMOR_BUILD_FUZZERS)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    list(APPEND variants fuzz_${name})
  endif()
  if(PAMOR_FUZZ_REPLAY)
    add_executable(fuzz_replay_${name} fuzz_${name}.cpp replay_main.cpp)
    add_test(NAME fuzz_replay_${name}
      COMMAND fuzz_replay_${name} ${PAMOR_FUZZ_DIR}/corpus/${name} ${PAMOR_FUZZ_DIR}/regressions/${name})
    # Under AddressSanitizer (PAMOR_SANITIZE), an allocation above 16 MB is a failure, as it is for
    # the fuzzers (scripts/fuzz.sh: -malloc_limit_mb=16); the test.sh sanitizer stage's options kept.
    set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS fuzz TIMEOUT 60
      ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:max_allocation_size_mb=16")
    list(APPEND variants fuzz_replay_${name})
  endif()
  foreach(t IN LISTS variants)
    target_link_libraries(${t} PRIVATE pamor::core ${ARG_LIBRARIES})
    target_include_directories(${t} PRIVATE ${PAMOR_FUZZ_DIR} ${ARG_INCLUDES})
    if(ARG_DEFINITIONS)
      target_compile_definitions(${t} PRIVATE ${ARG_DEFINITIONS})
    endif()
    pamor_target_warnings(${t})
  endforeach()
endfunction()

pamor_add_fuzz_target(bvh)
pamor_add_fuzz_target(motion_csv)
pamor_add_fuzz_target(numeric_csv)
pamor_add_fuzz_target(json)
pamor_add_fuzz_target(json_consumers INCLUDES ${PROJECT_SOURCE_DIR}/tools/pamor)
pamor_add_fuzz_target(safetensors)
pamor_add_fuzz_target(model_folder)
pamor_add_fuzz_target(command_log)
pamor_add_fuzz_target(tokenizer DEFINITIONS PAMOR_CLIP_MERGES="${PROJECT_SOURCE_DIR}/assets/text/clip_bpe_merges.txt")
if(TARGET pamor_lcm)
  pamor_add_fuzz_target(lcm_command LIBRARIES pamor::lcm)
  pamor_add_fuzz_target(lcm_log LIBRARIES pamor::lcm)
endif()
if(TARGET pamor_dds)
  pamor_add_fuzz_target(dds_messages LIBRARIES pamor::dds)
endif()
# The command parser is header-only: its harness needs the plugin's headers, not its server library
# (Boost.Beast), but is built only where the plugin is.
if(PAMOR_WITH_WEB)
  pamor_add_fuzz_target(web_command INCLUDES ${PROJECT_SOURCE_DIR}/plugins/web/include)
endif()
