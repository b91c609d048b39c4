cograsp_gtest(test_strategy SOURCES test_strategy.cc LIBS cograsp_planning)
cograsp_gtest(test_trial SOURCES test_trial.cc LIBS cograsp_planning)
cograsp_gtest(test_preplan_cache SOURCES test_preplan_cache.cc LIBS cograsp_planning cograsp_test_support)
cograsp_gtest(test_worker_pool SOURCES test_worker_pool.cc LIBS cograsp_planning)
# One process: EngineTest's fixture pre-plans two hypothesis sets once for its cases.
cograsp_gtest(test_engine SOURCES test_engine.cc LIBS cograsp_planning ONE_PROCESS)
cograsp_gtest(test_trial_session SOURCES test_trial_session.cc LIBS cograsp_planning cograsp_test_support
              LABELS integration)
cograsp_gtest(test_preplanner SOURCES test_preplanner.cc LIBS cograsp_planning cograsp_test_support
              LABELS integration)
cograsp_benchmark(bench_planning SOURCES bench_planning.cc LIBS cograsp_planning)
cograsp_gtest(test_plan_tool SOURCES test_plan_tool.cc LIBS nlohmann_json::nlohmann_json
              LABELS integration)
target_compile_definitions(test_plan_tool PRIVATE COGRASP_PLAN="$<TARGET_FILE:cograsp-plan>")
add_dependencies(test_plan_tool cograsp-plan)
add_test(NAME record_schema
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/record_schema.sh $<TARGET_FILE:cograsp-plan>
          ${CMAKE_CURRENT_BINARY_DIR}/record_schema_out)
set_tests_properties(record_schema PROPERTIES LABELS integration)
cograsp_gtest(test_scene SOURCES test_scene.cc LIBS cograsp_planning cograsp_test_support)
