# cograsp_replay: the self-contained replay page of a trial (see README.md).
# The viewer (viewer/, three.js) is installed from its package-lock.json with
# `npm ci` into BUILD/viewer and bundled there by esbuild into one script, which
# is compiled into this library. Without npm the library still builds, without
# the bundle: ReplayViewerAvailable() is false and no page is written; so too
# when npm ci or esbuild fails (a warning says so, cmake/build_viewer.cmake).
set(COGRASP_VIEWER_SOURCE ${COGRASP_SOURCE_DIR}/viewer)
set(COGRASP_VIEWER_BUILD ${CMAKE_BINARY_DIR}/viewer CACHE INTERNAL "npm tree of the viewer")
find_program(COGRASP_NPM npm)
find_program(COGRASP_NODE NAMES node nodejs)
set(bundle_cc ${CMAKE_CURRENT_BINARY_DIR}/replay_bundle.cc)
if(COGRASP_BUILD_VIEWER AND COGRASP_NPM AND COGRASP_NODE)
  file(GLOB viewer_sources CONFIGURE_DEPENDS ${COGRASP_VIEWER_SOURCE}/src/*.js)
  add_custom_command(OUTPUT ${bundle_cc}
    COMMAND ${CMAKE_COMMAND} -DNPM=${COGRASP_NPM} -DSOURCE=${COGRASP_VIEWER_SOURCE}
            -DTREE=${COGRASP_VIEWER_BUILD} -DOUT=${bundle_cc}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/build_viewer.cmake
    DEPENDS ${viewer_sources} ${COGRASP_VIEWER_SOURCE}/package.json
            ${COGRASP_VIEWER_SOURCE}/package-lock.json
            ${CMAKE_CURRENT_SOURCE_DIR}/cmake/build_viewer.cmake
            ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_bundle.cmake
    COMMENT "Viewer: npm ci (when the lock changed), esbuild bundle, embedding"
    VERBATIM)
  # The npm tree (BUILD/viewer/node_modules) the browser tests use.
  add_custom_target(cograsp_viewer_modules DEPENDS ${bundle_cc})
else()
  message(STATUS "cograsp_replay: npm or node not found, building without the replay viewer "
                 "(no replay.html pages, browser tests skipped)")
  add_custom_command(OUTPUT ${bundle_cc}
    COMMAND ${CMAKE_COMMAND} -DBUNDLE= -DNAME=kScript -DOUT=${bundle_cc}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_bundle.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_bundle.cmake
    COMMENT "Embedding an empty viewer bundle (no npm)"
    VERBATIM)
endif()

add_library(cograsp_replay src/replay_scene.cc src/replay_html.cc ${bundle_cc})
target_include_directories(cograsp_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cograsp_replay PUBLIC cograsp_planning nlohmann_json::nlohmann_json)
cograsp_warnings(cograsp_replay)

add_executable(cograsp-index tools/cograsp_index.cc)
target_link_libraries(cograsp-index PRIVATE cograsp_replay cograsp_logging)
cograsp_warnings(cograsp-index)
