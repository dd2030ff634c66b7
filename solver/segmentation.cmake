list(APPEND SOLVER_SRCS frame_source.cc background.cc silhouette.cc)
list(APPEND SOLVER_TESTS frame_source_test.cc background_test.cc silhouette_test.cc)
list(APPEND SOLVER_BENCH segmentation_bench.cc)
