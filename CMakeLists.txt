cmake_minimum_required(VERSION 3.22)
project(cograsp VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(COGRASP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(COGRASP_BUILD_DDS "Build the DDS messages, agent and referee" ON)
option(COGRASP_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(COGRASP_BUILD_VIEWER "Bundle the replay viewer (npm ci + esbuild) into cograsp_replay" ON)
# OFF: the unit tests (label unit) that the sanitizer tree also runs are neither built
# by default nor registered with ctest: run_tests.sh runs them once, in that tree.
option(COGRASP_UNIT_TESTS "Build and register the unit tests (label unit) in this tree" ON)
option(COGRASP_FUZZ "libFuzzer build (clang): tests/fuzz targets only (target cograsp_fuzz_targets)" OFF)

if(COGRASP_SANITIZE)
  # UBSan without three checks that cost the most compile time for what they add
  # here: vptr (dynamic-type checks on every member access of a polymorphic type),
  # null (ASan already reports a null dereference, with its stack) and alignment
  # (x86-64 tolerates misaligned loads; Eigen's own alignment assertions stay on in
  # this Debug tree). Measured on dense_simplex.cc and grasp.cc: 34.3 -> 22.6 and
  # 26.5 -> 18.5 CPU seconds per file (README, "How long it takes").
  set(COGRASP_UBSAN_OFF vptr,alignment,null)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=${COGRASP_UBSAN_OFF}
                      -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=${COGRASP_UBSAN_OFF})
  # GCC 12 reports a false -Wmaybe-uninitialized when copying structs that hold
  # std::optional<Eigen::Vector3d> (cograsp::Contact) at the sanitizer's -O1.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

if(COGRASP_FUZZ)
  # Every library the targets link is instrumented for coverage, ASan and UBSan;
  # only the fuzz programs link libFuzzer's main (tests/fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

# The linker: lld (Debian lld, installed with the test packages) when present, else
# the compiler's default (GNU ld). Measured on an ASan+UBSan test program
# (test_engine): 1.1 s CPU with GNU ld, 0.4 s with lld; the suite links about a
# hundred programs (docs/build_speed.md).
option(COGRASP_LLD "Link with lld when it is installed" ON)
if(COGRASP_LLD)
  find_program(COGRASP_LLD_EXECUTABLE ld.lld)
  if(COGRASP_LLD_EXECUTABLE)
    add_link_options(-fuse-ld=lld)
  endif()
endif()

# Unity builds (CMake UNITY_BUILD) of the libraries: each library's sources are
# compiled up to 16 at a time as one file, so the headers they share (Eigen,
# nlohmann/json, Fast DDS) are parsed, and their inline functions compiled and
# instrumented, once per batch instead of once per file (docs/build_speed.md).
# The unit tests of each test directory likewise become one program built as a
# unity build (cograsp_gtest, cmake/CograspHelpers.cmake), with the same ctest
# tests; the other programs and tests compile as before. OFF by default,
# so that a normal build (the demo's, a developer's) compiles every file alone
# and a missing #include shows there; run_tests.sh turns it on for its three
# trees (setup.sh --unity for the Release tree).
option(COGRASP_UNITY_BUILD "Compile each library's sources in batches (CMake UNITY_BUILD)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(CograspHelpers)

# Dependencies: every one from a Debian package (launch_scripts/setup.sh).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(Qhull REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fcl REQUIRED)
find_package(assimp REQUIRED)
find_package(urdfdom REQUIRED)
if(COGRASP_BUILD_DDS)
  find_package(fastcdr REQUIRED)
  find_package(fastrtps REQUIRED)
endif()
find_package(GTest REQUIRED)
if(COGRASP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
# The Python module (python/) is for the system interpreter unless told otherwise:
# a pyenv python3 on PATH has no Debian pybind11, numpy or pandas.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
option(COGRASP_BUILD_PYTHON "Build the Python module (python/)" ${pybind11_FOUND})

# Source directory of the project, compiled into the tests and benchmarks only
# (libraries find config files through common/config's search path).
set(COGRASP_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# Programs find config/ by walking up from their own folder to one that holds
# config/tasks.yaml or share/cograsp/config/tasks.yaml (common/config). A build
# tree inside the source tree finds the source tree's; one outside it gets
# share/cograsp/config, a link to the source tree's config/, so its programs
# and tests find the shipped files as an installed tree's would.
file(RELATIVE_PATH _cograsp_build_in_source ${COGRASP_SOURCE_DIR} ${CMAKE_BINARY_DIR})
if(_cograsp_build_in_source MATCHES "^\\.\\.(/|$)" OR IS_ABSOLUTE "${_cograsp_build_in_source}")
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/cograsp)
  file(CREATE_LINK ${COGRASP_SOURCE_DIR}/config ${CMAKE_BINARY_DIR}/share/cograsp/config SYMBOLIC)
endif()

add_subdirectory(common/config)
add_subdirectory(common/logging)
add_subdirectory(quality)
add_subdirectory(common)
add_subdirectory(plan)
if(COGRASP_BUILD_DDS)
  foreach(dir idl agent observer)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()

if(COGRASP_BUILD_PYTHON)
  add_subdirectory(python)
endif()

enable_testing()
include(GoogleTest)
add_subdirectory(tests)

if(COGRASP_UNITY_BUILD)
  cograsp_unity_libraries(${CMAKE_CURRENT_SOURCE_DIR})
endif()

# `cmake --build B --target cograsp_programs` builds the command-line programs
# only (what launch_scripts/demo.sh runs), not the tests and benchmarks.
add_custom_target(cograsp_programs)
foreach(program cograsp-quality cograsp-grasp cograsp-plan cograsp-experiment cograsp-agent
                cograsp-referee cograsp-watch cograsp-index)
  if(TARGET ${program})
    add_dependencies(cograsp_programs ${program})
  endif()
endforeach()
