# solver/evidence: the part network's evidence (issue 21; beyond the paper), run with OpenCV DNN.
# Depends on core only, so any stage of the solver can use it.
silmocap_add_library(silmocap_solver_evidence
  SRCS
    part_crop.cc
    part_evidence.cc
    part_evidence_options.cc
  DEPS silmocap_core
  PRIVATE_DEPS ${OpenCV_LIBS} nlohmann_json::nlohmann_json
)
# The default model's path is relative to the repository root (PartEvidenceOptions::model).
target_compile_definitions(silmocap_solver_evidence PRIVATE SILMOCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
silmocap_add_test(silmocap_solver_evidence_test
  SRCS part_crop_test.cc part_evidence_test.cc
  DEPS silmocap_solver_evidence
)
silmocap_add_benchmark(silmocap_solver_evidence_bench
  SRCS part_evidence_bench.cc
  DEPS silmocap_solver_evidence ${OpenCV_LIBS}
)
