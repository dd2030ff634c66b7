list(APPEND CORE_SRCS image_io.cc)
list(APPEND CORE_TESTS image_io_test.cc)
