list(APPEND SOLVER_SRCS fit2d.cc similarity.cc model_drawer.cc angle_search.cc contour_analysis.cc)
list(APPEND SOLVER_TESTS similarity_test.cc angle_search_test.cc contour_analysis_test.cc fit2d_test.cc)
list(APPEND SOLVER_BENCH fit2d_bench.cc)
