# Instrumented builds, each in a build folder of its own (never build/):
#   SILMOCAP_SANITIZE=ON  AddressSanitizer + UndefinedBehaviorSanitizer on every target
#                         (scripts/test-sanitize: build-asan/, GCC or clang).
#   SILMOCAP_FUZZ=ON      the same plus libFuzzer coverage, and the targets in tests/fuzz/
#                         (scripts/fuzz: build-fuzz/, clang only: libFuzzer is part of clang).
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
