list(APPEND SYNTH_SRCS motion_source.cc joint_map.cc)
list(APPEND SYNTH_TESTS motion_source_test.cc)
