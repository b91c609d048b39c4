# libFuzzer targets (tests/fuzz/README.md). In the libFuzzer build
# (-DCOGRASP_FUZZ=ON, clang-14) they are the only targets built
# (cograsp_fuzz_targets); the normal build registers none of them: the suite
# runs tests/fuzz/run_fuzz_suite.sh as a stage of launch_scripts/run_tests.sh.
#
# Each target compiles only the sources its reader reaches, not the libraries
# those sources belong to: the readers are a sixth of the libraries' code, and
# the instrumented build of everything was what kept fuzzing out of the suite.
# The sources are built with -ffunction-sections and the targets linked with
# --gc-sections, so a function of a compiled file that the target never reaches
# (convert.cc's senders, which reach the pre-planners) may name a symbol that
# no compiled file defines. A missing definition that is reached is a link
# error, not a silent gap. (-z start-stop-gc: without it GNU ld keeps every
# section that a __start_/__stop_ symbol names, and the coverage and ASan
# metadata sections of every function are such sections.)
set(cograsp_fuzz_target_names
  fuzz_trial fuzz_experiment fuzz_hand fuzz_object fuzz_task fuzz_quality_input fuzz_mesh
  fuzz_convert)

if(COGRASP_FUZZ)
  # Optimisation of the fuzzed code: -O1 (libFuzzer's usual setting) for
  # campaigns; the suite passes -O0, which compiles in about half the CPU time
  # (tests/fuzz/README.md) and is fast enough for its fixed runs.
  set(COGRASP_FUZZ_OPT "-O1" CACHE STRING "Optimisation flag of the fuzzed sources (-O0 or -O1)")
  set(fuzz_flags ${COGRASP_FUZZ_OPT} -ffunction-sections -fdata-sections)
  set(src ${PROJECT_SOURCE_DIR})

  # cograsp_fuzz_sources(NAME SOURCES... LIBS... INCLUDES...): a static library of
  # some of a library's sources, built with the fuzz flags.
  function(cograsp_fuzz_sources name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;INCLUDES" ${ARGN})
    add_library(${name} STATIC ${ARG_SOURCES})
    target_include_directories(${name} PUBLIC ${ARG_INCLUDES})
    target_link_libraries(${name} PUBLIC ${ARG_LIBS})
    target_compile_options(${name} PRIVATE ${fuzz_flags})
    cograsp_warnings(${name})
  endfunction()

  # The task library and the cograsp-quality JSON reader (no epsilon, no hull).
  cograsp_fuzz_sources(cograsp_fuzz_quality
    SOURCES ${src}/quality/src/contact.cc ${src}/quality/src/task.cc ${src}/quality/src/input.cc
    INCLUDES ${src}/quality/include ${src}/quality/src
    LIBS Eigen3::Eigen nlohmann_json::nlohmann_json cograsp_config)
  # Hands, meshes and objects as loaded (no grasp simulation, no collision queries).
  cograsp_fuzz_sources(cograsp_fuzz_model
    SOURCES ${src}/common/model/src/fcl_util.cc ${src}/common/model/src/hand.cc
            ${src}/common/model/src/hand_parser.cc ${src}/common/model/src/mesh.cc
            ${src}/common/model/src/object.cc ${src}/common/model/src/pose.cc
    INCLUDES ${src}/common/model/include ${src}/quality/include ${src}/common/model/src
             ${urdfdom_INCLUDE_DIRS}
    LIBS Eigen3::Eigen cograsp_config fcl assimp::assimp yaml-cpp ${urdfdom_LIBRARIES}
         Threads::Threads spdlog::spdlog)
  # The trial reader, and the checksum of the task file (trial_cache.cc).
  cograsp_fuzz_sources(cograsp_fuzz_trial
    SOURCES ${src}/common/planning/src/trial.cc ${src}/common/planning/src/trial_cache.cc
    INCLUDES ${src}/common/planning/include ${src}/common/model/include
    LIBS cograsp_fuzz_quality cograsp_config yaml-cpp Eigen3::Eigen nlohmann_json::nlohmann_json)

  # The whole libraries the targets link get the same optimisation.
  target_compile_options(cograsp_config PRIVATE ${COGRASP_FUZZ_OPT})
  if(COGRASP_BUILD_DDS)
    target_compile_options(cograsp_messages PRIVATE ${COGRASP_FUZZ_OPT})
  endif()

  add_library(cograsp_fuzz_util STATIC fuzz_util.cc)
  target_compile_definitions(cograsp_fuzz_util PRIVATE COGRASP_SOURCE_DIR="${COGRASP_SOURCE_DIR}")
  target_compile_options(cograsp_fuzz_util PRIVATE ${fuzz_flags})
  cograsp_warnings(cograsp_fuzz_util)

  # cograsp_fuzzer(NAME SOURCES... LIBS...): NAME.cc plus extra sources.
  function(cograsp_fuzzer name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${name}.cc ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE cograsp_fuzz_util ${ARG_LIBS})
    target_compile_definitions(${name} PRIVATE COGRASP_SOURCE_DIR="${COGRASP_SOURCE_DIR}")
    target_compile_options(${name} PRIVATE ${fuzz_flags})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer -Wl,--gc-sections -Wl,-z,start-stop-gc)
    cograsp_warnings(${name})
  endfunction()

  cograsp_fuzzer(fuzz_trial LIBS cograsp_fuzz_trial)
  cograsp_fuzzer(fuzz_experiment
    SOURCES ${src}/common/experiment/src/experiment.cc
    LIBS cograsp_fuzz_trial yaml-cpp nlohmann_json::nlohmann_json)
  target_include_directories(fuzz_experiment PRIVATE ${src}/common/experiment/include)
  cograsp_fuzzer(fuzz_hand LIBS cograsp_fuzz_model)
  cograsp_fuzzer(fuzz_object LIBS cograsp_fuzz_model)
  cograsp_fuzzer(fuzz_task LIBS cograsp_fuzz_quality)
  cograsp_fuzzer(fuzz_quality_input LIBS cograsp_fuzz_quality nlohmann_json::nlohmann_json)
  cograsp_fuzzer(fuzz_mesh LIBS cograsp_fuzz_model)

  if(COGRASP_BUILD_DDS)
    # The receiving conversions of trial specs and observations and the CDR
    # deserialisers of every message they and the hypotheses travel in.
    cograsp_fuzzer(fuzz_convert
      SOURCES ${src}/common/protocol/src/convert.cc ${src}/common/dds/src/pose.cc
      LIBS cograsp_fuzz_trial cograsp_messages fastcdr)
    target_include_directories(fuzz_convert PRIVATE ${src}/common/protocol/include
                               ${src}/common/dds/include ${src}/common/model/include)

    # Campaigns only (launch_scripts/fuzz.sh fuzz_hypotheses): the hypotheses'
    # conversion, which rebuilds every grasp through the hand model, collision
    # and quality code, so it links the whole instrumented planning library.
    cograsp_fuzzer(fuzz_hypotheses
      SOURCES ${src}/common/protocol/src/convert.cc ${src}/common/dds/src/pose.cc
      LIBS cograsp_planning cograsp_messages fastcdr)
    target_include_directories(fuzz_hypotheses PRIVATE ${src}/common/protocol/include
                               ${src}/common/dds/include)

    # Writes the seed corpora of fuzz_convert and fuzz_hypotheses from the demo
    # trial (tests/fuzz/README.md).
    add_executable(fuzz_convert_seeds fuzz_convert_seeds.cc
                   ${src}/common/protocol/src/convert.cc ${src}/common/dds/src/pose.cc)
    target_link_libraries(fuzz_convert_seeds PRIVATE cograsp_planning cograsp_messages fastrtps)
    target_include_directories(fuzz_convert_seeds PRIVATE ${src}/common/protocol/include
                               ${src}/common/dds/include)
    target_compile_definitions(fuzz_convert_seeds PRIVATE COGRASP_SOURCE_DIR="${COGRASP_SOURCE_DIR}")
  endif()

  add_custom_target(cograsp_fuzz_targets DEPENDS ${cograsp_fuzz_target_names})
endif()
