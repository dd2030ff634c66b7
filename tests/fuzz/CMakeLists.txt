# One fuzz target per loader. With SILMOCAP_FUZZ=ON (clang; scripts/fuzz builds build-fuzz/) each
# is a libFuzzer binary in <build>/fuzz/. In every other build with tests each target is linked
# with replay_main.cc instead and replays its committed corpus (seeds and the regression file of
# every crash found, corpus/<target>/) as the ctest fuzz_corpus_<target>, label "fuzz".
function(silmocap_add_fuzzer target)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  if(SILMOCAP_FUZZ)
    set(exe ${target})
    add_executable(${exe} ${target}.cc)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer,address,undefined)
    set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  elseif(SILMOCAP_BUILD_TESTS)
    set(exe ${target}_replay)
    add_executable(${exe} ${target}.cc replay_main.cc)
    add_test(NAME fuzz_corpus_${target}
             COMMAND ${exe} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(fuzz_corpus_${target} PROPERTIES LABELS fuzz TIMEOUT 120)
  else()
    return()
  endif()
  target_link_libraries(${exe} PRIVATE ${ARG_DEPS} silmocap_warnings)
endfunction()

silmocap_add_fuzzer(fuzz_bvh DEPS silmocap_core)
silmocap_add_fuzzer(fuzz_user_inputs DEPS silmocap_core)
silmocap_add_fuzzer(fuzz_records DEPS silmocap_core)
silmocap_add_fuzzer(fuzz_image DEPS silmocap_core)
silmocap_add_fuzzer(fuzz_joint_map DEPS silmocap_synth)
silmocap_add_fuzzer(fuzz_config DEPS silmocap_experiments)
silmocap_add_fuzzer(fuzz_sweep DEPS silmocap_experiments)
