# cograsp_quality: contact wrenches, epsilon, Q-distance, tasks (DESIGN §4).
add_library(cograsp_quality
  src/contact.cc
  src/task.cc
  src/dense_simplex.cc
  src/epsilon.cc
  src/expanding_polytope.cc
  src/qdistance.cc
  src/support.cc
  src/input.cc
  src/report.cc)
target_include_directories(cograsp_quality
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(cograsp_quality
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json cograsp_config
  PRIVATE Qhull::qhull_r)
cograsp_warnings(cograsp_quality)

# The command-line tool: contacts in (JSON), quality out (JSON).
add_executable(cograsp-quality tools/cograsp_quality.cc)
target_link_libraries(cograsp-quality PRIVATE cograsp_quality cograsp_logging nlohmann_json::nlohmann_json)
cograsp_warnings(cograsp-quality)
