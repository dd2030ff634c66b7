list(APPEND CORE_SRCS user_inputs.cc)
list(APPEND CORE_TESTS user_inputs_test.cc)
