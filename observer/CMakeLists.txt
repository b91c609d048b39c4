add_executable(cograsp-referee referee_main.cc)
target_link_libraries(cograsp-referee PRIVATE cograsp_protocol cograsp_logging CLI11::CLI11)
cograsp_warnings(cograsp-referee)

# cograsp-watch: read-only live view (cpp-httplib: Debian libcpp-httplib-dev,
# a compiled library with its pkg-config file).
pkg_check_modules(HTTPLIB IMPORTED_TARGET cpp-httplib)
if(HTTPLIB_FOUND)
  add_executable(cograsp-watch cograsp_watch.cc)
  target_link_libraries(cograsp-watch PRIVATE cograsp_dds cograsp_logging PkgConfig::HTTPLIB
                        nlohmann_json::nlohmann_json Threads::Threads)
  cograsp_warnings(cograsp-watch)
else()
  message(STATUS "cograsp-watch skipped: cpp-httplib not found (Debian libcpp-httplib-dev)")
endif()
