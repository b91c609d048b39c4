# Network-fault suite (issue 6, docs/faults.md): real agent and referee
# processes on separate network namespaces, driven by launch_scripts/fault_trial.sh.
# Needs root and `ip netns`; each test skips with a message otherwise.
if(COGRASP_BUILD_DDS)
  cograsp_gtest(test_faults SOURCES test_faults.cc
                LIBS cograsp_test_support nlohmann_json::nlohmann_json LABELS faults)
  target_compile_definitions(test_faults PRIVATE
    COGRASP_AGENT="$<TARGET_FILE:cograsp-agent>"
    COGRASP_REFEREE="$<TARGET_FILE:cograsp-referee>"
    COGRASP_PLAN="$<TARGET_FILE:cograsp-plan>")
  add_dependencies(test_faults cograsp-agent cograsp-referee cograsp-plan)
endif()
