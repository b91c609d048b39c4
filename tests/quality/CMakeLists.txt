# Unit tests and benchmark of the grasp-quality library (quality/).
set(_quality_internal ${COGRASP_SOURCE_DIR}/quality/src)

# A test of the list below is built once its source file exists.
function(quality_test name)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cc)
    cograsp_gtest(${name} SOURCES ${name}.cc LIBS cograsp_quality PkgConfig::CLP cograsp_test_support)
    target_include_directories(${name} PRIVATE ${_quality_internal})
  endif()
endfunction()

quality_test(test_contact)
quality_test(test_task)
quality_test(test_epsilon)
quality_test(test_qdistance)
quality_test(test_hull)
quality_test(test_dense_simplex)
quality_test(test_report)
quality_test(test_quality_tool)
if(TARGET test_quality_tool)
  target_compile_definitions(test_quality_tool PRIVATE
    COGRASP_QUALITY_TOOL="$<TARGET_FILE:cograsp-quality>")
  add_dependencies(test_quality_tool cograsp-quality)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_quality.cc)
  cograsp_benchmark(bench_quality SOURCES bench_quality.cc LIBS cograsp_quality Qhull::qhull_r PkgConfig::CLP)
endif()
if(TARGET bench_quality)
  target_include_directories(bench_quality PRIVATE ${_quality_internal})
endif()
