# render_command.cc: renderer owner; solve_command.cc: solver-pipeline owner; the rest: harness.
list(APPEND EXPERIMENTS_SRCS render_command.cc solve_command.cc run_command.cc report_command.cc
     sweep_command.cc gate_command.cc)
list(APPEND EXPERIMENTS_SRCS config.cc)
list(APPEND EXPERIMENTS_SRCS build_info.cc)
set_source_files_properties(build_info.cc PROPERTIES
  COMPILE_DEFINITIONS "SILMOCAP_YAML_CPP_VERSION=\"${yaml-cpp_VERSION}\""
  INCLUDE_DIRECTORIES "${OpenCV_INCLUDE_DIRS}")
list(APPEND EXPERIMENTS_TESTS config_test.cc)
# solver_keys: the solver.* key table (pipeline owner).
list(APPEND EXPERIMENTS_SRCS solver_keys.cc)
list(APPEND EXPERIMENTS_TESTS solver_keys_test.cc)
list(APPEND EXPERIMENTS_SRCS run_experiment.cc)
list(APPEND EXPERIMENTS_SRCS taylor_baseline.cc)
list(APPEND EXPERIMENTS_SRCS report.cc)
list(APPEND EXPERIMENTS_SRCS gate.cc)
list(APPEND EXPERIMENTS_SRCS sweep.cc)
silmocap_add_benchmark(pipeline_bench SRCS pipeline_bench.cc
  DEPS silmocap_synth silmocap_solver TBB::tbb)
