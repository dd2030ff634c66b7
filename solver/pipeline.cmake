list(APPEND SOLVER_SRCS lift3d.cc keyframes.cc interpolation.cc solve_pipeline.cc overlay.cc)
list(APPEND SOLVER_TESTS lift3d_test.cc keyframes_test.cc interpolation_test.cc)
