# render_command.cc: renderer owner; solve_command.cc: solver-pipeline owner; the rest: harness.
list(APPEND EXPERIMENTS_SRCS render_command.cc solve_command.cc run_command.cc report_command.cc
     sweep_command.cc gate_command.cc)
