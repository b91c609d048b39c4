# Process-level tests: real cograsp-agent / cograsp-referee processes over DDS.
if(COGRASP_BUILD_DDS)
  # The process helpers (process.cc), compiled once for the tests that use them.
  add_library(cograsp_integration_process OBJECT process.cc)
  target_link_libraries(cograsp_integration_process PUBLIC cograsp_test_support)
  cograsp_warnings(cograsp_integration_process)

  cograsp_gtest(test_dds_trials SOURCES test_dds_trials.cc $<TARGET_OBJECTS:cograsp_integration_process>
                LIBS cograsp_test_support nlohmann_json::nlohmann_json LABELS integration)
  target_compile_definitions(test_dds_trials PRIVATE
    COGRASP_AGENT="$<TARGET_FILE:cograsp-agent>"
    COGRASP_REFEREE="$<TARGET_FILE:cograsp-referee>"
    COGRASP_PLAN="$<TARGET_FILE:cograsp-plan>")
  add_dependencies(test_dds_trials cograsp-agent cograsp-referee cograsp-plan)

  # Hostile input over the wire: a plain participant publishes every kind of
  # sample the nodes must drop while real trials run (domain 91).
  add_executable(hostile_peer hostile_peer.cc)
  target_link_libraries(hostile_peer PRIVATE cograsp_dds)
  cograsp_warnings(hostile_peer)
  cograsp_gtest(test_hostile_input SOURCES test_hostile_input.cc $<TARGET_OBJECTS:cograsp_integration_process>
                LIBS cograsp_test_support nlohmann_json::nlohmann_json LABELS integration)
  target_compile_definitions(test_hostile_input PRIVATE
    COGRASP_AGENT="$<TARGET_FILE:cograsp-agent>"
    COGRASP_REFEREE="$<TARGET_FILE:cograsp-referee>"
    COGRASP_PLAN="$<TARGET_FILE:cograsp-plan>"
    HOSTILE_PEER="$<TARGET_FILE:hostile_peer>")
  add_dependencies(test_hostile_input hostile_peer cograsp-agent cograsp-referee cograsp-plan)

  # Agents' pre-planning cache across processes (run_trial.sh --cache, domain 97).
  add_test(NAME agent_cache
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/agent_cache.sh ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/agent_cache_out)
  set_tests_properties(agent_cache PROPERTIES LABELS integration TIMEOUT 700)
endif()

# Interop with another vendor: Cyclone DDS programs, compiled by Cyclone's
# idlc from idl/*.idl and linked only to libddsc. One reads the referee's
# TrialResult of a run_trial.sh trial (and, in its "spy" mode, is the
# unauthenticated outsider of tests/security); the other announces a trial
# from TrialSpec's typed fields to two agents (domain 71). Skipped (not built)
# when Cyclone DDS (Debian cyclonedds-dev) is not installed.
find_program(CYCLONE_IDLC idlc)
find_library(CYCLONE_DDSC ddsc)
find_path(CYCLONE_INCLUDE_DIR dds/dds.h)
if(COGRASP_BUILD_DDS AND CYCLONE_IDLC AND CYCLONE_DDSC AND CYCLONE_INCLUDE_DIR)
  set(cyclone_gen ${CMAKE_CURRENT_BINARY_DIR}/cyclone)
  set(idl_dir ${PROJECT_SOURCE_DIR}/idl)
  file(MAKE_DIRECTORY ${cyclone_gen})
  set(cyclone_sources "")
  set(cyclone_outputs "")
  set(cyclone_commands "")
  set(cyclone_idls "")
  foreach(type Common TrialSpec AgentStatus Hypotheses ExecutedGrasp Observation TrialResult)
    list(APPEND cyclone_sources ${cyclone_gen}/${type}.c)
    list(APPEND cyclone_outputs ${cyclone_gen}/${type}.c ${cyclone_gen}/${type}.h)
    list(APPEND cyclone_idls ${idl_dir}/${type}.idl)
    # Case-sensitive: Hypotheses has a field "hypotheses", which IDL's
    # case-insensitive rule would refuse.
    list(APPEND cyclone_commands COMMAND ${CYCLONE_IDLC} -f case-sensitive -I ${idl_dir}
         ${idl_dir}/${type}.idl)
  endforeach()
  add_custom_command(
    OUTPUT ${cyclone_outputs}
    ${cyclone_commands}
    DEPENDS ${cyclone_idls}
    WORKING_DIRECTORY ${cyclone_gen}
    COMMENT "Cyclone idlc: idl/*.idl"
    VERBATIM)
  # Generated code: built without warnings as errors (not ours to fix), once for
  # both programs.
  add_library(cyclone_types OBJECT ${cyclone_sources})
  set_target_properties(cyclone_types PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
  target_include_directories(cyclone_types PUBLIC ${cyclone_gen} ${CYCLONE_INCLUDE_DIR})
  target_compile_options(cyclone_types PRIVATE -w)
  add_executable(cyclone_read_trial_result cyclone/read_trial_result.c $<TARGET_OBJECTS:cyclone_types>)
  set_target_properties(cyclone_read_trial_result PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
  target_include_directories(cyclone_read_trial_result PRIVATE ${cyclone_gen} ${CYCLONE_INCLUDE_DIR})
  target_link_libraries(cyclone_read_trial_result PRIVATE ${CYCLONE_DDSC})
  target_compile_options(cyclone_read_trial_result PRIVATE
    $<$<COMPILE_LANGUAGE:C>:-Wall -Wextra -Werror>)
  # Announces a trial from TrialSpec's typed fields (a name=value file) and
  # prints the agents' AgentStatus, Hypotheses and ExecutedGrasp.
  add_executable(cyclone_announce_trial cyclone/announce_trial.c $<TARGET_OBJECTS:cyclone_types>)
  set_target_properties(cyclone_announce_trial PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
  target_include_directories(cyclone_announce_trial PRIVATE ${cyclone_gen} ${CYCLONE_INCLUDE_DIR})
  target_link_libraries(cyclone_announce_trial PRIVATE ${CYCLONE_DDSC} m)
  target_compile_options(cyclone_announce_trial PRIVATE
    $<$<COMPILE_LANGUAGE:C>:-Wall -Wextra -Werror>)

  # The test computes the spec's checksums and resolved paths with cograsp's
  # libraries (cograsp_planning); the Cyclone programs know only the IDL.
  cograsp_gtest(test_cyclone_interop SOURCES test_cyclone_interop.cc $<TARGET_OBJECTS:cograsp_integration_process>
                LIBS cograsp_test_support cograsp_planning nlohmann_json::nlohmann_json
                LABELS integration)
  target_compile_definitions(test_cyclone_interop PRIVATE
    CYCLONE_READER="$<TARGET_FILE:cyclone_read_trial_result>"
    CYCLONE_ANNOUNCER="$<TARGET_FILE:cyclone_announce_trial>"
    COGRASP_AGENT="$<TARGET_FILE:cograsp-agent>"
    COGRASP_BUILD_DIR="${PROJECT_BINARY_DIR}"
    COGRASP_PLAN="$<TARGET_FILE:cograsp-plan>")
  add_dependencies(test_cyclone_interop cyclone_read_trial_result cyclone_announce_trial
                   cograsp-agent cograsp-referee cograsp-plan)
endif()
