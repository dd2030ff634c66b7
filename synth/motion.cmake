list(APPEND SYNTH_SRCS motion_source.cc joint_map.cc)
list(APPEND SYNTH_TESTS motion_source_test.cc)
# joint_map.cc parses mapping files with yaml-cpp. silmocap_synth is created after this fragment is
# included, so the link is deferred to the end of the directory.
cmake_language(DEFER CALL target_link_libraries silmocap_synth PRIVATE yaml-cpp)
