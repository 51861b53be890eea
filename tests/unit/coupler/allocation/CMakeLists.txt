# Its own executable: it replaces the global operator new to count allocations.
lecosim_add_gtest(coupler_allocation_tests
  SOURCES test_no_allocation.cpp
  LIBS lecosim::coupler
  LABELS unit)
