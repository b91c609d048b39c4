# cograsp_replay: the self-contained replay page of a trial (see README.md).
# The viewer (viewer/, three.js) is installed from its package-lock.json with
# `npm ci` into BUILD/viewer and bundled there by esbuild into one script, which
# is compiled into this library. Without npm the library still builds, without
# the bundle: ReplayViewerAvailable() is false and no page is written.
set(COGRASP_VIEWER_SOURCE ${COGRASP_SOURCE_DIR}/viewer)
set(COGRASP_VIEWER_BUILD ${CMAKE_BINARY_DIR}/viewer CACHE INTERNAL "npm tree of the viewer")
find_program(COGRASP_NPM npm)
find_program(COGRASP_NODE NAMES node nodejs)
set(bundle "")
if(COGRASP_NPM AND COGRASP_NODE)
  file(MAKE_DIRECTORY ${COGRASP_VIEWER_BUILD})
  set(modules_stamp ${COGRASP_VIEWER_BUILD}/node_modules/.package-lock.json)
  # npm ci only when the lock file changed (the stamp is npm's own copy of it).
  # PUPPETEER_SKIP_DOWNLOAD: puppeteer-core never downloads a browser; the tests
  # use Debian's chromium.
  add_custom_command(OUTPUT ${modules_stamp}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${COGRASP_VIEWER_SOURCE}/package.json
            ${COGRASP_VIEWER_SOURCE}/package-lock.json ${COGRASP_VIEWER_BUILD}/
    COMMAND ${CMAKE_COMMAND} -E env PUPPETEER_SKIP_DOWNLOAD=1
            ${COGRASP_NPM} ci --no-audit --no-fund --loglevel=error --prefix ${COGRASP_VIEWER_BUILD}
    COMMAND ${CMAKE_COMMAND} -E touch ${modules_stamp}
    DEPENDS ${COGRASP_VIEWER_SOURCE}/package.json ${COGRASP_VIEWER_SOURCE}/package-lock.json
    WORKING_DIRECTORY ${COGRASP_VIEWER_BUILD}
    COMMENT "npm ci: viewer packages (three, esbuild, puppeteer-core) into ${COGRASP_VIEWER_BUILD}"
    VERBATIM)
  add_custom_target(cograsp_viewer_modules DEPENDS ${modules_stamp})
  file(GLOB viewer_sources CONFIGURE_DEPENDS ${COGRASP_VIEWER_SOURCE}/src/*.js)
  set(bundle ${COGRASP_VIEWER_BUILD}/replay.bundle.js)
  add_custom_command(OUTPUT ${bundle}
    COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${COGRASP_VIEWER_BUILD}/node_modules
            ${COGRASP_VIEWER_BUILD}/node_modules/.bin/esbuild ${COGRASP_VIEWER_SOURCE}/src/replay.js
            --bundle --minify --format=iife --target=es2020 --log-level=warning
            --outfile=${bundle}
    DEPENDS ${viewer_sources} ${modules_stamp}
    COMMENT "esbuild: viewer/src/replay.js -> ${bundle}"
    VERBATIM)
else()
  message(STATUS "cograsp_replay: npm or node not found, building without the replay viewer "
                 "(no replay.html pages, browser tests skipped)")
endif()

set(bundle_cc ${CMAKE_CURRENT_BINARY_DIR}/replay_bundle.cc)
add_custom_command(OUTPUT ${bundle_cc}
  COMMAND ${CMAKE_COMMAND} -DBUNDLE=${bundle} -DNAME=kScript -DOUT=${bundle_cc}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_bundle.cmake
  DEPENDS ${bundle} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_bundle.cmake
  COMMENT "Embedding the viewer bundle"
  VERBATIM)

add_library(cograsp_replay src/replay_scene.cc src/replay_html.cc ${bundle_cc})
target_include_directories(cograsp_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cograsp_replay PUBLIC cograsp_planning nlohmann_json::nlohmann_json)
cograsp_warnings(cograsp_replay)

add_executable(cograsp-index tools/cograsp_index.cc)
target_link_libraries(cograsp-index PRIVATE cograsp_replay)
cograsp_warnings(cograsp-index)
