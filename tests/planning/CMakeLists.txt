cograsp_gtest(test_strategy SOURCES test_strategy.cc LIBS cograsp_planning)
cograsp_gtest(test_trial SOURCES test_trial.cc LIBS cograsp_planning)
cograsp_gtest(test_engine SOURCES test_engine.cc LIBS cograsp_planning)
cograsp_gtest(test_in_process_trial SOURCES test_in_process_trial.cc LIBS cograsp_planning
              LABELS integration)
cograsp_benchmark(bench_planning SOURCES bench_planning.cc LIBS cograsp_planning)
