if(TARGET lecosim_liggghts)
  lecosim_add_gtest(test_liggghts_session
    SOURCES test_liggghts_session.cpp
    LIBS    lecosim::liggghts
    LABELS  integration liggghts_fix)
endif()
