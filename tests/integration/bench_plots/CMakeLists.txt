lecosim_add_python_test(bench_plot_scaling
  SCRIPT test_plot_scaling.py
  ARGS   ${CMAKE_CURRENT_BINARY_DIR}
  LABELS integration bad-input)
