# Installs the viewer's npm packages (only when package-lock.json changed) into
# TREE, bundles SOURCE/src/replay.js with esbuild there, and writes OUT (the C++
# source holding the bundle, embed_bundle.cmake). If npm or esbuild fails (e.g.
# the registry is unreachable), it warns and writes OUT without a bundle: the
# build goes on, and programs say that they write no replay page.
#   cmake -DNPM=npm -DSOURCE=viewer -DTREE=BUILD/viewer -DOUT=file.cc -P build_viewer.cmake
set(ok TRUE)
set(stamp "${TREE}/node_modules/.package-lock.json")
if(NOT EXISTS "${stamp}" OR "${SOURCE}/package-lock.json" IS_NEWER_THAN "${stamp}")
  file(MAKE_DIRECTORY "${TREE}")
  file(COPY "${SOURCE}/package.json" "${SOURCE}/package-lock.json" DESTINATION "${TREE}")
  message(STATUS "npm ci: viewer packages (three, esbuild, puppeteer-core) into ${TREE}")
  # PUPPETEER_SKIP_DOWNLOAD: puppeteer-core never downloads a browser; the tests
  # use Debian's chromium.
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env PUPPETEER_SKIP_DOWNLOAD=1
                          "${NPM}" ci --no-audit --no-fund --loglevel=error
                  WORKING_DIRECTORY "${TREE}" RESULT_VARIABLE rc)
  if(rc EQUAL 0)
    file(TOUCH "${stamp}")
  else()
    message(WARNING "npm ci failed (${rc}) in ${TREE}: building without the replay viewer")
    set(ok FALSE)
  endif()
endif()
set(BUNDLE "")
if(ok)
  set(bundle "${TREE}/replay.bundle.js")
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env "NODE_PATH=${TREE}/node_modules"
                          "${TREE}/node_modules/.bin/esbuild" "${SOURCE}/src/replay.js"
                          --bundle --minify --format=iife --target=es2020 --log-level=warning
                          "--outfile=${bundle}"
                  RESULT_VARIABLE rc)
  if(rc EQUAL 0)
    set(BUNDLE "${bundle}")
  else()
    message(WARNING "esbuild failed (${rc}): building without the replay viewer")
  endif()
endif()
set(NAME kScript)
include("${CMAKE_CURRENT_LIST_DIR}/embed_bundle.cmake")
# The output is newer than its inputs even when its text did not change.
file(TOUCH "${OUT}")
