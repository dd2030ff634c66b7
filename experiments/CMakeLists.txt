# experiments: configs, runner, sweeps, gate, reports, and the CLI.
set(EXPERIMENTS_SRCS)
set(EXPERIMENTS_TESTS)
include(${CMAKE_CURRENT_SOURCE_DIR}/commands.cmake)

silmocap_add_library(silmocap_experiments
  SRCS ${EXPERIMENTS_SRCS}
  DEPS silmocap_core silmocap_synth silmocap_solver silmocap_eval
  PRIVATE_DEPS CLI11::CLI11 yaml-cpp nlohmann_json::nlohmann_json TBB::tbb
)
target_compile_definitions(silmocap_experiments PRIVATE SILMOCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(silmocap main.cc)
target_link_libraries(silmocap PRIVATE silmocap_experiments CLI11::CLI11 silmocap_warnings)
set_target_properties(silmocap PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

silmocap_add_test(silmocap_experiments_test SRCS ${EXPERIMENTS_TESTS}
  DEPS silmocap_experiments yaml-cpp nlohmann_json::nlohmann_json)
