if(TARGET lecosim_liggghts)
  add_executable(test_liggghts_session test_liggghts_session.cpp)
  target_link_libraries(test_liggghts_session PRIVATE lecosim::liggghts GTest::gtest_main)
  gtest_discover_tests(test_liggghts_session
    PROPERTIES LABELS "integration;liggghts_fix"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
endif()
