# Each owner appends its end-to-end test files here.
list(APPEND E2E_TESTS solve_e2e_test.cc)
list(APPEND E2E_TESTS harness_e2e_test.cc)
