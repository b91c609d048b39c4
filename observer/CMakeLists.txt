add_executable(cograsp-referee referee_main.cc)
target_link_libraries(cograsp-referee PRIVATE cograsp_protocol CLI11::CLI11)
cograsp_warnings(cograsp-referee)
