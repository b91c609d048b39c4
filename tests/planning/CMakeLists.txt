cograsp_gtest(test_strategy SOURCES test_strategy.cc LIBS cograsp_planning)
