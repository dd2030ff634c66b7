list(APPEND CORE_SRCS bvh.cc bvh_writer.cc)
list(APPEND CORE_TESTS body_model_test.cc pose_test.cc camera_test.cc orientation_test.cc
     frame_records_test.cc bvh_test.cc bvh_writer_test.cc)
list(APPEND CORE_BENCH bvh_bench.cc)
