# Cross-module and end-to-end tests (unit tests sit beside their code).
set(E2E_TESTS)
include(${CMAKE_CURRENT_SOURCE_DIR}/e2e.cmake)
if(E2E_TESTS)
  silmocap_add_test(silmocap_e2e_test SRCS ${E2E_TESTS}
    DEPS silmocap_experiments silmocap_synth silmocap_solver silmocap_eval nlohmann_json::nlohmann_json)
  add_dependencies(silmocap_e2e_test silmocap)
endif()
