# One INTERFACE target with the project's warning flags, linked PRIVATE into every target of ours.
add_library(silmocap_warnings INTERFACE)
target_compile_options(silmocap_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(SILMOCAP_WERROR)
  target_compile_options(silmocap_warnings INTERFACE -Werror)
endif()
