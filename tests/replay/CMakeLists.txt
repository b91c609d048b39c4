# Browser tests of the replay page (label "browser"): cograsp-plan writes the
# replay of a shipped trial (and of a test-only three-agent, mixed-hand trial),
# then Debian's chromium, headless and offline, driven by puppeteer-core from the
# build's npm tree (common/replay runs `npm ci` there), checks it.
cograsp_gtest(test_replay_json SOURCES test_replay_json.cc
              LIBS cograsp_replay cograsp_test_support)

# The referee's page: run_trial.sh runs box-NTS-DI over DDS and the referee writes
# RESULTS/box-NTS-DI/replay.html; checked without a browser here (file, embedded
# scene JSON against result.json), in chromium below.
# DDS domains of these tests (each its own, none shared with another test of the
# suite, so that ctest -j runs them beside any other): 121 replay_referee_dds,
# 122 replay_referee_aborted, 123 watch_browser; run_trial.sh and the scripts read
# COGRASP_DOMAIN.
set(referee_out ${CMAKE_CURRENT_BINARY_DIR}/referee)
if(TARGET cograsp_viewer_modules AND TARGET cograsp-agent AND TARGET cograsp-referee)
  find_program(COGRASP_NODE_EXE NAMES node nodejs REQUIRED)
  add_test(NAME replay_referee_dds
           COMMAND ${COGRASP_NODE_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/test_referee_replay.cjs
                   ${COGRASP_SOURCE_DIR}/config/trials/box-NTS-DI.yaml ${referee_out})
  set_tests_properties(replay_referee_dds PROPERTIES FIXTURES_SETUP replay_referee
    LABELS "dds" TIMEOUT 400
    ENVIRONMENT "COGRASP_RUN_TRIAL=${COGRASP_SOURCE_DIR}/launch_scripts/run_trial.sh;COGRASP_BUILD=${CMAKE_BINARY_DIR};COGRASP_DOMAIN=121")
  # An aborted trial's page: the referee alone, discovery times out.
  add_test(NAME replay_referee_aborted
           COMMAND ${COGRASP_NODE_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/test_referee_replay.cjs --alone
                   ${CMAKE_CURRENT_SOURCE_DIR}/abort-discovery.yaml ${referee_out}-aborted)
  set_tests_properties(replay_referee_aborted PROPERTIES FIXTURES_SETUP replay_referee_aborted
    LABELS "dds" TIMEOUT 120 ENVIRONMENT "COGRASP_REFEREE=$<TARGET_FILE:cograsp-referee>;COGRASP_DOMAIN=122")
endif()

find_program(COGRASP_CHROMIUM NAMES chromium chromium-browser)
if(NOT TARGET cograsp_viewer_modules OR NOT COGRASP_CHROMIUM)
  message(STATUS "browser tests skipped: npm/node or chromium not found")
  return()
endif()
find_program(COGRASP_NODE_EXE NAMES node nodejs REQUIRED)

set(browser_env COGRASP_VIEWER_MODULES=${COGRASP_VIEWER_BUILD}/node_modules
                COGRASP_CHROMIUM=${COGRASP_CHROMIUM})
set(out ${CMAKE_CURRENT_BINARY_DIR})

# The pages: fixtures, written once per ctest run.
foreach(case box-T3-DE three-agents)
  if(case STREQUAL "three-agents")
    set(trial ${CMAKE_CURRENT_SOURCE_DIR}/three-agents.yaml)
  else()
    set(trial ${COGRASP_SOURCE_DIR}/config/trials/${case}.yaml)
  endif()
  add_test(NAME replay_page_${case}
           COMMAND $<TARGET_FILE:cograsp-plan> --trial ${trial} --out ${out}/${case} --threads 2)
  set_tests_properties(replay_page_${case} PROPERTIES FIXTURES_SETUP replay_${case}
                       LABELS "browser" TIMEOUT 300)
  add_test(NAME replay_browser_${case}
           COMMAND ${COGRASP_NODE_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/test_replay_page.cjs ${out}/${case})
  set_tests_properties(replay_browser_${case} PROPERTIES FIXTURES_REQUIRED replay_${case}
                       LABELS "browser" TIMEOUT 200 ENVIRONMENT "${browser_env}")
endforeach()

# The live view: while run_trial.sh runs a trial over DDS, cograsp-watch's page
# shows both agents and then the result.
if(TARGET cograsp-watch AND TARGET cograsp-agent AND TARGET cograsp-referee)
  add_test(NAME watch_browser
           COMMAND ${COGRASP_NODE_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/test_watch.cjs
                   ${COGRASP_SOURCE_DIR}/config/trials/box-NTS-DI.yaml ${out}/watch)
  set_tests_properties(watch_browser PROPERTIES LABELS "browser;dds" TIMEOUT 400
    ENVIRONMENT "${browser_env};COGRASP_WATCH=$<TARGET_FILE:cograsp-watch>;COGRASP_RUN_TRIAL=${COGRASP_SOURCE_DIR}/launch_scripts/run_trial.sh;COGRASP_BUILD=${CMAKE_BINARY_DIR};COGRASP_DOMAIN=123")
endif()

# The referee's page of box-NTS-DI (written by replay_referee_dds) in chromium.
if(TEST replay_referee_dds)
  add_test(NAME replay_browser_referee
           COMMAND ${COGRASP_NODE_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/test_replay_page.cjs
                   ${referee_out}/box-NTS-DI)
  set_tests_properties(replay_browser_referee PROPERTIES FIXTURES_REQUIRED replay_referee
                       LABELS "browser;dds" TIMEOUT 200 ENVIRONMENT "${browser_env}")
  add_test(NAME replay_browser_referee_aborted
           COMMAND ${COGRASP_NODE_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/test_replay_page.cjs
                   ${referee_out}-aborted/box-abort-discovery)
  set_tests_properties(replay_browser_referee_aborted PROPERTIES
                       FIXTURES_REQUIRED replay_referee_aborted
                       LABELS "browser;dds" TIMEOUT 200 ENVIRONMENT "${browser_env}")
endif()
