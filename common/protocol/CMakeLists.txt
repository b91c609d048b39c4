# cograsp_protocol: conversions between planning types and DDS messages, and the
# agent / referee protocol nodes. Depends on cograsp_planning and cograsp_dds, and
# privately on cograsp_replay (the referee's replay page).
add_library(cograsp_protocol
  src/agent_node.cc
  src/convert.cc
  src/hearing.cc
  src/referee_node.cc
  src/referee_replay.cc
  src/wire_check.cc
)
target_include_directories(cograsp_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cograsp_protocol PUBLIC cograsp_planning cograsp_dds
                      PRIVATE cograsp_replay spdlog::spdlog)
cograsp_warnings(cograsp_protocol)
