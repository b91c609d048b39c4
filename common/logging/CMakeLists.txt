# cograsp_logging: the one way a cograsp program logs (spdlog's default logger,
# --log-level, COGRASP_LOG_LEVEL). A leaf: spdlog and CLI11 only. See README.md.
add_library(cograsp_logging src/logging.cc)
target_include_directories(cograsp_logging
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(cograsp_logging PUBLIC spdlog::spdlog CLI11::CLI11)
cograsp_warnings(cograsp_logging)
