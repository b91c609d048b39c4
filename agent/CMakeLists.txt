add_executable(cograsp-agent agent_main.cc)
target_link_libraries(cograsp-agent PRIVATE cograsp_protocol cograsp_logging CLI11::CLI11)
cograsp_warnings(cograsp-agent)
