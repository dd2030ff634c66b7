# Each owner appends its end-to-end test files here.
