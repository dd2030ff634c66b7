# synth: motion sources (BVH retargeting) and the Embree renderer with ground truth.
set(SYNTH_SRCS)
set(SYNTH_TESTS)
set(SYNTH_BENCH)
include(${CMAKE_CURRENT_SOURCE_DIR}/motion.cmake)  # BVH retargeting, joint maps, resampling
include(${CMAKE_CURRENT_SOURCE_DIR}/render.cmake)  # Embree renderer, ground truth

silmocap_add_library(silmocap_synth
  SRCS ${SYNTH_SRCS}
  DEPS silmocap_core
  PRIVATE_DEPS embree OpenImageIO::OpenImageIO TBB::tbb nlohmann_json::nlohmann_json
)
silmocap_add_test(silmocap_synth_test SRCS ${SYNTH_TESTS}
  DEPS silmocap_synth nlohmann_json::nlohmann_json ${OpenCV_LIBS})
if(SYNTH_BENCH)
  silmocap_add_benchmark(silmocap_synth_bench SRCS ${SYNTH_BENCH} DEPS silmocap_synth)
endif()
