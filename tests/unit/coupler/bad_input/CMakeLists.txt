# Refusals: inputs that must be rejected with a clear message.
lecosim_add_gtest(coupler_bad_input_tests
  SOURCES test_bad_input.cpp
  LIBS lecosim::coupler
  LABELS unit bad-input)
target_include_directories(coupler_bad_input_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
