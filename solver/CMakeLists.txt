# solver: the paper's method (background, silhouette, 2D fit, 3D lift, key frames, outputs).
set(SOLVER_SRCS)
set(SOLVER_TESTS)
set(SOLVER_BENCH)
include(${CMAKE_CURRENT_SOURCE_DIR}/fit2d.cmake)         # Algorithms 1-6
include(${CMAKE_CURRENT_SOURCE_DIR}/segmentation.cmake)  # frame source, background, silhouette
include(${CMAKE_CURRENT_SOURCE_DIR}/pipeline.cmake)      # lift, key frames, pipeline, outputs

silmocap_add_library(silmocap_solver
  SRCS ${SOLVER_SRCS}
  DEPS silmocap_core
  PRIVATE_DEPS ${OpenCV_LIBS} TBB::tbb nlohmann_json::nlohmann_json Ceres::ceres
)
silmocap_add_test(silmocap_solver_test SRCS ${SOLVER_TESTS}
  DEPS silmocap_solver ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
if(SOLVER_BENCH)
  silmocap_add_benchmark(silmocap_solver_bench SRCS ${SOLVER_BENCH} DEPS silmocap_solver ${OpenCV_LIBS})
endif()
