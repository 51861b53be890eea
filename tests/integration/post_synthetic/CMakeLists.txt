lecosim_add_python_test(post_synthetic
  SCRIPT test_post_synthetic.py
  ARGS   ${CMAKE_CURRENT_BINARY_DIR}
  LABELS integration cases)

lecosim_add_python_test(post_intervals
  SCRIPT test_intervals.py
  LABELS integration cases)
