# The libFuzzer build (COGRASP_FUZZ, clang) builds the fuzz targets only.
if(COGRASP_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

# The test tree mirrors the sources: tests/<library>/ holds one gtest file per
# unit (test_*.cc), and that library's benchmark programs (bench_*.cc).
foreach(dir support config logging quality model plot planning experiment dds integration faults replay python security fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    if((dir STREQUAL "dds" OR dir STREQUAL "security") AND NOT COGRASP_BUILD_DDS)
      continue()
    endif()
    if(dir STREQUAL "python" AND NOT COGRASP_BUILD_PYTHON)
      continue()
    endif()
    add_subdirectory(${dir})
  endif()
endforeach()

# `cmake --build B --target cograsp_unit_tests` builds just what `ctest -L unit`
# runs (and the programs those tests call): the sanitizer stage of
# launch_scripts/run_tests.sh builds no more than it runs.
get_property(_unit_tests GLOBAL PROPERTY COGRASP_UNIT_TESTS)
add_custom_target(cograsp_unit_tests)
add_dependencies(cograsp_unit_tests ${_unit_tests})

# `cmake --build B --target cograsp_sanitizer_dds` builds the process-level DDS
# tests that the sanitizer stage of launch_scripts/run_tests.sh runs in its
# ASan+UBSan tree beside the unit tests (a few cases of each, by name): real
# agent, referee and peer processes, every one of them instrumented.
if(COGRASP_BUILD_DDS)
  add_custom_target(cograsp_sanitizer_dds)
  add_dependencies(cograsp_sanitizer_dds test_dds_liveliness test_dds_trials test_hostile_input)
endif()
