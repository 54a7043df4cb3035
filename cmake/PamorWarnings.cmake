# pamor_target_warnings(<target>): the project's warning set on a compiled target.
function(pamor_target_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
    if(PAMOR_WARNINGS_AS_ERRORS)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
  if(PAMOR_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${PAMOR_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      # GCC 12's sanitizer instrumentation makes -Wmaybe-uninitialized fire inside its own AVX-512
      # intrinsics (the `__m512d __Y = __Y;` idiom of _mm512_undefined_pd, reached from Eigen's
      # reductions): false positives, so off in sanitizer builds only; Release builds keep it.
      target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
    endif()
    target_link_options(${target} PRIVATE -fsanitize=${PAMOR_SANITIZE})
  endif()
endfunction()
