# The instrumented build (scripts/test-sanitize and scripts/fuzz share it: build-asan/, clang,
# RelWithDebInfo), never build/:
#   SILMOCAP_SANITIZE=ON  AddressSanitizer + UndefinedBehaviorSanitizer on every target.
#   SILMOCAP_FUZZ=ON      the same plus libFuzzer's coverage instrumentation, and the libFuzzer
#                         targets of tests/fuzz/ (clang only: libFuzzer is part of clang).
# One build serves both so that CI compiles the project instrumented once, not twice (the unit
# tests run with the coverage instrumentation too; it only slows them a little).
# UBSan is made fatal (-fno-sanitize-recover) so that undefined behaviour fails the test or the
# fuzz run instead of printing a line that nobody reads.
if(SILMOCAP_SANITIZE OR SILMOCAP_FUZZ)
  set(_silmocap_san -fsanitize=address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer)
  if(SILMOCAP_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "SILMOCAP_FUZZ needs clang (libFuzzer): configure with "
                          "-DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz does)")
    endif()
    list(APPEND _silmocap_san -fsanitize=fuzzer-no-link)
  endif()
  add_compile_options(${_silmocap_san})
  add_link_options(-fsanitize=address,undefined)
endif()
