# Tests of cograsp_experiment: statistics against hand-computed values, experiment
# files (expansion, ids, seeds, errors), the report's tables (by hand) and formatting, the runner against TrialSession, and an
# end-to-end run of launch_scripts/run_experiments.sh (label integration).
cograsp_gtest(test_statistics SOURCES test_statistics.cc LIBS cograsp_experiment cograsp_test_support)
cograsp_gtest(test_experiment_file SOURCES test_experiment_file.cc LIBS cograsp_experiment cograsp_test_support)
cograsp_gtest(test_experiment_report SOURCES test_experiment_report.cc LIBS cograsp_experiment cograsp_test_support)
cograsp_gtest(test_shard SOURCES test_shard.cc LIBS cograsp_experiment cograsp_test_support)
cograsp_gtest(test_experiment_runner SOURCES test_experiment_runner.cc LIBS cograsp_experiment cograsp_test_support)

add_test(NAME experiment_end_to_end
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end.sh ${CMAKE_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/end_to_end_out
  WORKING_DIRECTORY ${COGRASP_SOURCE_DIR})
set_tests_properties(experiment_end_to_end PROPERTIES LABELS integration TIMEOUT 600)
