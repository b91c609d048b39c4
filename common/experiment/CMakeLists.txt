# cograsp_experiment: experiment files, batches of trials, statistics and the
# report (tables and figures). See README.md.
add_library(cograsp_experiment
  src/experiment.cc
  src/paper_reference.cc
  src/report.cc
  src/report_tables.cc
  src/runner.cc
  src/shard.cc
  src/statistics.cc
)
target_include_directories(cograsp_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cograsp_experiment
  PUBLIC cograsp_planning nlohmann_json::nlohmann_json
  PRIVATE cograsp_config cograsp_figures cograsp_plot yaml-cpp Boost::headers)
cograsp_warnings(cograsp_experiment)

add_executable(cograsp-experiment tools/cograsp_experiment.cc)
target_link_libraries(cograsp-experiment PRIVATE cograsp_experiment cograsp_logging)
cograsp_warnings(cograsp-experiment)
