# core: the shared vocabulary (body model, poses, cameras, records, user inputs, BVH, image I/O).
set(CORE_SRCS
  status.cc
  body_model.cc
  pose.cc
  camera.cc
  orientation.cc
  frame_records.cc
  progress.cc
)
set(CORE_TESTS)
set(CORE_BENCH)
include(${CMAKE_CURRENT_SOURCE_DIR}/bvh.cmake)          # BVH read/write + core tests
include(${CMAKE_CURRENT_SOURCE_DIR}/image_io.cmake)     # PNG/JPEG I/O (OpenImageIO)
include(${CMAKE_CURRENT_SOURCE_DIR}/user_inputs.cmake)  # user-input records and YAML

silmocap_add_library(silmocap_core
  SRCS ${CORE_SRCS}
  DEPS glm::glm fmt::fmt
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp OpenImageIO::OpenImageIO
)
silmocap_add_test(silmocap_core_test SRCS ${CORE_TESTS} DEPS silmocap_core nlohmann_json::nlohmann_json)
if(CORE_BENCH)
  silmocap_add_benchmark(silmocap_core_bench SRCS ${CORE_BENCH} DEPS silmocap_core)
endif()
