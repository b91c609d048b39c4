# Process-level tests: real cograsp-agent / cograsp-referee processes over DDS.
if(COGRASP_BUILD_DDS)
  cograsp_gtest(test_dds_trials SOURCES test_dds_trials.cc process.cc
                LIBS cograsp_test_support nlohmann_json::nlohmann_json LABELS integration)
  target_compile_definitions(test_dds_trials PRIVATE
    COGRASP_AGENT="$<TARGET_FILE:cograsp-agent>"
    COGRASP_REFEREE="$<TARGET_FILE:cograsp-referee>"
    COGRASP_PLAN="$<TARGET_FILE:cograsp-plan>")
  add_dependencies(test_dds_trials cograsp-agent cograsp-referee cograsp-plan)
endif()
