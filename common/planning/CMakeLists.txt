# cograsp_planning: pre-planners, the pair engine, post-planning strategies,
# observation model, trial files and records. See README.md.
add_library(cograsp_planning
  src/agent_planner.cc
  src/argmax_tuple.cc
  src/engine.cc
  src/expectation.cc
  src/hypothesis.cc
  src/joint_quality.cc
  src/matrices.cc
  src/metric.cc
  src/observation.cc
  src/planner_da.cc
  src/planner_de.cc
  src/planner_di.cc
  src/post_planner.cc
  src/preplan_cache.cc
  src/preplanner.cc
  src/preplanner_primitive.cc
  src/preplanner_trajectory.cc
  src/referee.cc
  src/result.cc
  src/trial.cc
  src/trial_cache.cc
  src/trial_session.cc
  src/worker_pool.cc
)
target_include_directories(cograsp_planning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cograsp_planning
  PUBLIC cograsp_config cograsp_model cograsp_quality Eigen3::Eigen nlohmann_json::nlohmann_json
         Threads::Threads
  PRIVATE yaml-cpp)
cograsp_warnings(cograsp_planning)

add_executable(cograsp-preplan tools/cograsp_preplan.cc)
target_link_libraries(cograsp-preplan PRIVATE cograsp_planning cograsp_logging)
cograsp_warnings(cograsp-preplan)
