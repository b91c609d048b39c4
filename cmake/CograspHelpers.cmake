# Helpers shared by every CMakeLists.txt of the project.

# cograsp_warnings(TARGET): our own code builds with -Wall -Wextra -Werror.
# Generated code (fastddsgen) does not call this.
# The libFuzzer build uses clang, whose warnings differ from GCC's: there they
# are reported, not fatal (the GCC build keeps -Werror).
function(cograsp_warnings target)
  if(COGRASP_FUZZ)
    target_compile_options(${target} PRIVATE -Wall -Wextra)
  else()
    target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  endif()
endfunction()

# cograsp_gtest(NAME SOURCES... LIBS libs... [LABELS labels...] [ONE_PROCESS]):
# one gtest executable per unit, registered with gtest_discover_tests (one ctest
# test per gtest case, each in a process of its own). ONE_PROCESS registers the
# whole executable as one ctest test instead: for a suite whose shared fixture
# (SetUpTestSuite) is the expensive part, which per-case processes would redo.
#
# COGRASP_UNITY_BUILD (the suite's instrumented trees): the unit tests of one
# directory (label unit only, not ONE_PROCESS) are compiled into one executable,
# unit_tests_<directory>, as a unity build (cograsp_unit_test_group below), and
# their own executables are built on request only and not registered. The ctest
# tests are the same: one per gtest case, by the case's name.
function(cograsp_gtest name)
  cmake_parse_arguments(ARG "ONE_PROCESS" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE COGRASP_SOURCE_DIR="${COGRASP_SOURCE_DIR}")
  cograsp_warnings(${name})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  if(COGRASP_UNITY_BUILD AND ARG_LABELS STREQUAL "unit" AND NOT ARG_ONE_PROCESS)
    set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL TRUE)
    get_property(members DIRECTORY PROPERTY COGRASP_UNIT_GROUP)
    if(NOT members)
      cmake_language(DEFER CALL cograsp_unit_test_group)
    endif()
    set_property(DIRECTORY APPEND PROPERTY COGRASP_UNIT_GROUP ${name})
    return()
  endif()
  if("unit" IN_LIST ARG_LABELS)
    set_property(GLOBAL APPEND PROPERTY COGRASP_UNIT_TESTS ${name})
    # COGRASP_UNIT_TESTS OFF: built on request only (target cograsp_unit_tests) and
    # not registered (the sanitizer tree, built with DDS, runs every unit test).
    if(NOT COGRASP_UNIT_TESTS)
      set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL TRUE)
      return()
    endif()
  endif()
  if(ARG_ONE_PROCESS)
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${COGRASP_SOURCE_DIR})
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT 600)
    return()
  endif()
  cograsp_gtest_register(${name} "${ARG_LABELS}")
endfunction()

# cograsp_gtest_register(TARGET LABELS): one ctest test per gtest case of TARGET.
function(cograsp_gtest_register target labels)
  gtest_discover_tests(${target}
    WORKING_DIRECTORY ${COGRASP_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${labels}" TIMEOUT 300)
endfunction()

# cograsp_unit_test_group(): run at the end of a test directory's CMakeLists.txt
# (COGRASP_UNITY_BUILD), after the properties its unit tests were given there.
# Their sources, libraries, include directories, definitions, options and
# dependencies go to one executable, unit_tests_<directory>, compiled as unity
# batches: gtest, Eigen, nlohmann-json and the project's headers are parsed, and
# their inline code compiled and instrumented, once per batch instead of once per
# test file (docs/build_speed.md). Each file's file-local names must then be
# distinct from the other files' of its directory (a file-specific namespace
# around its anonymous one, e.g. tests/quality/test_epsilon.cc); a file that
# cannot be changed is compiled alone with the SKIP_UNITY_BUILD_INCLUSION source
# property, in the same executable. One unit test alone in its directory is
# registered as it is.
function(cograsp_unit_test_group)
  get_property(members DIRECTORY PROPERTY COGRASP_UNIT_GROUP)
  list(LENGTH members count)
  if(count EQUAL 1)
    set(group ${members})
    set_target_properties(${group} PROPERTIES EXCLUDE_FROM_ALL FALSE)
  else()
    get_filename_component(dir ${CMAKE_CURRENT_SOURCE_DIR} NAME)
    set(group unit_tests_${dir})
    cograsp_unity_executable(${group} ${members})
  endif()
  set_property(GLOBAL APPEND PROPERTY COGRASP_UNIT_TESTS ${group})
  if(NOT COGRASP_UNIT_TESTS)
    set_target_properties(${group} PROPERTIES EXCLUDE_FROM_ALL TRUE)
    return()
  endif()
  cograsp_gtest_register(${group} unit)
endfunction()

# cograsp_unity_executable(NAME MEMBERS...): an executable NAME of the MEMBERS'
# sources, with the union of their build properties, compiled as unity batches of
# up to 16 files.
function(cograsp_unity_executable name)
  set(properties LINK_LIBRARIES INCLUDE_DIRECTORIES COMPILE_DEFINITIONS COMPILE_OPTIONS LINK_OPTIONS)
  foreach(property SOURCES MANUALLY_ADDED_DEPENDENCIES ${properties})
    set(${property})
    foreach(member ${ARGN})
      get_target_property(value ${member} ${property})
      if(value)
        list(APPEND ${property} ${value})
      endif()
    endforeach()
    list(REMOVE_DUPLICATES ${property})
  endforeach()
  add_executable(${name} ${SOURCES})
  foreach(property ${properties})
    set_property(TARGET ${name} PROPERTY ${property} ${${property}})
  endforeach()
  if(MANUALLY_ADDED_DEPENDENCIES)
    add_dependencies(${name} ${MANUALLY_ADDED_DEPENDENCIES})
  endif()
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 16)
endfunction()

# cograsp_benchmark(NAME SOURCES... LIBS libs...): a Google Benchmark program.
function(cograsp_benchmark name)
  if(NOT COGRASP_BUILD_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE COGRASP_SOURCE_DIR="${COGRASP_SOURCE_DIR}")
  cograsp_warnings(${name})
endfunction()

# cograsp_unity_libraries(DIR): UNITY_BUILD (batches of 16) on every library target
# with more than one source defined in DIR and below (COGRASP_UNITY_BUILD). A source
# whose file-local names clash with another's in its library is kept out of the
# batches with the SKIP_UNITY_BUILD_INCLUSION source property.
function(cograsp_unity_libraries dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target ${targets})
    get_target_property(type ${target} TYPE)
    get_target_property(sources ${target} SOURCES)
    list(LENGTH sources count)
    if(type MATCHES "^(STATIC|SHARED|OBJECT)_LIBRARY$" AND count GREATER 1)
      set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 16)
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdir ${subdirs})
    cograsp_unity_libraries(${subdir})
  endforeach()
endfunction()
