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
function(cograsp_gtest name)
  cmake_parse_arguments(ARG "ONE_PROCESS" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE COGRASP_SOURCE_DIR="${COGRASP_SOURCE_DIR}")
  cograsp_warnings(${name})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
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
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${COGRASP_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT 300)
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
