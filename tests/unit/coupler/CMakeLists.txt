# Unit tests of coupler/: formulas against independently evaluated expressions, conservation,
# analytic fields; bad_input/ holds the inputs that must be refused with a clear message,
# allocation/ checks that an exchange allocates nothing per call.
lecosim_add_gtest(coupler_unit_tests
  SOURCES test_formulas.cpp test_grid.cpp test_averaging.cpp test_exchange.cpp test_smoothing.cpp test_fast_math.cpp
          test_coupling.cpp
  LIBS lecosim::coupler
  LABELS unit)
# the blocks of a decomposed grid, each in its own thread, their halo messages in memory
find_package(Threads REQUIRED)
lecosim_add_gtest(coupler_block_exchange_tests
  SOURCES test_block_exchange.cpp
  LIBS lecosim::coupler Threads::Threads
  LABELS unit parallel)
add_subdirectory(bad_input)
add_subdirectory(allocation)
