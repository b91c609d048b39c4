# cograsp_model: objects, hands, collision, grasp simulation, scene export
# (DESIGN §3, §5.1-§5.4). Uses only the Contact/WrenchFrame structs of quality
# (header only); the tool links cograsp_quality for the numbers.
add_library(cograsp_model
  src/collision.cc
  src/fcl_util.cc
  src/grasp.cc
  src/hand.cc
  src/hand_parser.cc
  src/mesh.cc
  src/object.cc
  src/pose.cc
  src/scene_export.cc)
target_include_directories(cograsp_model
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/quality/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${urdfdom_INCLUDE_DIRS})
target_link_libraries(cograsp_model
  PUBLIC Eigen3::Eigen
  PRIVATE cograsp_config fcl assimp::assimp yaml-cpp ${urdfdom_LIBRARIES} Threads::Threads
          spdlog::spdlog)
cograsp_warnings(cograsp_model)

# The tool's JSON output, shared with the Python module (python/).
add_library(cograsp_grasp_report tools/grasp_report.cc)
target_include_directories(cograsp_grasp_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(cograsp_grasp_report
  PUBLIC cograsp_model cograsp_quality nlohmann_json::nlohmann_json)
cograsp_warnings(cograsp_grasp_report)

add_executable(cograsp-grasp tools/cograsp_grasp.cc)
target_link_libraries(cograsp-grasp PRIVATE cograsp_grasp_report cograsp_logging)
cograsp_warnings(cograsp-grasp)
