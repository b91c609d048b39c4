# libFuzzer targets (tests/fuzz/README.md). In the libFuzzer build
# (-DCOGRASP_FUZZ=ON, clang-14) they are the only targets built
# (cograsp_fuzz_targets); in the normal build, the `fuzz` ctest stage
# configures that build itself and runs each target a fixed number of times.
set(cograsp_fuzz_target_names
  fuzz_trial fuzz_experiment fuzz_hand fuzz_object fuzz_task fuzz_quality_input fuzz_mesh
  fuzz_convert)

if(COGRASP_FUZZ)
  add_library(cograsp_fuzz_util STATIC fuzz_util.cc)
  target_compile_definitions(cograsp_fuzz_util PRIVATE COGRASP_SOURCE_DIR="${COGRASP_SOURCE_DIR}")
  cograsp_warnings(cograsp_fuzz_util)

  # cograsp_fuzzer(NAME SOURCES... LIBS...): NAME.cc plus extra sources.
  function(cograsp_fuzzer name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${name}.cc ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE cograsp_fuzz_util ${ARG_LIBS})
    target_compile_definitions(${name} PRIVATE COGRASP_SOURCE_DIR="${COGRASP_SOURCE_DIR}")
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    cograsp_warnings(${name})
  endfunction()

  cograsp_fuzzer(fuzz_trial LIBS cograsp_planning)
  # The experiment reader alone (not the runner and its figures).
  cograsp_fuzzer(fuzz_experiment
    SOURCES ${PROJECT_SOURCE_DIR}/common/experiment/src/experiment.cc
    LIBS cograsp_planning yaml-cpp nlohmann_json::nlohmann_json)
  target_include_directories(fuzz_experiment PRIVATE ${PROJECT_SOURCE_DIR}/common/experiment/include)
  cograsp_fuzzer(fuzz_hand LIBS cograsp_model)
  cograsp_fuzzer(fuzz_object LIBS cograsp_model)
  cograsp_fuzzer(fuzz_task LIBS cograsp_quality)
  cograsp_fuzzer(fuzz_quality_input LIBS cograsp_quality nlohmann_json::nlohmann_json)
  cograsp_fuzzer(fuzz_mesh LIBS cograsp_model)
  # The conversions alone (not the nodes): convert.cc, the messages, planning.
  cograsp_fuzzer(fuzz_convert
    SOURCES ${PROJECT_SOURCE_DIR}/common/protocol/src/convert.cc
    LIBS cograsp_planning cograsp_messages)
  target_include_directories(fuzz_convert PRIVATE ${PROJECT_SOURCE_DIR}/common/protocol/include)

  # Writes CDR seeds for fuzz_convert (tests/fuzz/fuzz_convert/corpus) from the demo trial.
  add_executable(fuzz_convert_seeds fuzz_convert_seeds.cc
                 ${PROJECT_SOURCE_DIR}/common/protocol/src/convert.cc)
  target_link_libraries(fuzz_convert_seeds PRIVATE cograsp_planning cograsp_messages)
  target_include_directories(fuzz_convert_seeds PRIVATE ${PROJECT_SOURCE_DIR}/common/protocol/include)
  target_compile_definitions(fuzz_convert_seeds PRIVATE COGRASP_SOURCE_DIR="${COGRASP_SOURCE_DIR}")

  add_custom_target(cograsp_fuzz_targets DEPENDS ${cograsp_fuzz_target_names})
endif()
# The normal build registers no fuzz test: launch_scripts/run_tests.sh runs
# tests/fuzz/run_fuzz_suite.sh as a stage of its own (a clang build beside build/).
