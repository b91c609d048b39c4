# cograsp_config: the one reader of YAML config files, the config search path and
# safe ids. The lowest library: depends on yaml-cpp only. See README.md.
add_library(cograsp_config
  src/config_error.cc
  src/config_path.cc
  src/config_reader.cc
  src/safe_id.cc)
target_include_directories(cograsp_config
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(cograsp_config PUBLIC yaml-cpp)
cograsp_warnings(cograsp_config)
