# eval: metrics and the simulated user. Depends on core only, so it can score any method.
set(EVAL_SRCS metrics.cc procrustes.cc simulated_user.cc)
set(EVAL_TESTS metrics_test.cc procrustes_test.cc simulated_user_test.cc)
silmocap_add_library(silmocap_eval
  SRCS ${EVAL_SRCS}
  DEPS silmocap_core
  PRIVATE_DEPS Eigen3::Eigen
)
silmocap_add_test(silmocap_eval_test SRCS ${EVAL_TESTS} DEPS silmocap_eval)
silmocap_add_benchmark(silmocap_eval_bench SRCS metrics_bench.cc DEPS silmocap_eval)
