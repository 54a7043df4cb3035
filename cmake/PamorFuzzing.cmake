# PAMOR_BUILD_FUZZERS=ON: the libFuzzer build of fuzz/ (scripts/fuzz.sh makes one in build-fuzz/).
# Clang only. Everything compiled from here on (the plugins' libraries included) gets libFuzzer's
# coverage instrumentation and AddressSanitizer + UndefinedBehaviorSanitizer, any report fatal, so
# that the fuzzers see the branches of the code they drive and every defect ends the run.
include_guard(GLOBAL)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PAMOR_BUILD_FUZZERS needs Clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                      "configure with -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 (or run scripts/fuzz.sh)")
endif()
set(PAMOR_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
add_compile_options("$<$<COMPILE_LANG_AND_ID:CXX,Clang>:${PAMOR_FUZZ_FLAGS}>" "$<$<COMPILE_LANG_AND_ID:C,Clang>:${PAMOR_FUZZ_FLAGS}>")
add_link_options(-fsanitize=address,undefined)
