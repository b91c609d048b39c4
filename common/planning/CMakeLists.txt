# cograsp_planning: pre-planners, the pair engine, post-planning strategies,
# observation model and trial files. See README.md.
add_library(cograsp_planning
  src/joint_quality.cc
  src/argmax_tuple.cc
  src/expectation.cc
  src/post_planner.cc
  src/planner_di.cc
  src/planner_da.cc
  src/planner_de.cc
)
target_include_directories(cograsp_planning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cograsp_planning PUBLIC Threads::Threads)
cograsp_warnings(cograsp_planning)
