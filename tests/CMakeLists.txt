# The test tree mirrors the sources: tests/<library>/ holds one gtest file per
# unit (test_*.cc), and that library's benchmark programs (bench_*.cc).
foreach(dir support quality model plot planning experiment dds integration faults)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    if(dir STREQUAL "dds" AND NOT COGRASP_BUILD_DDS)
      continue()
    endif()
    add_subdirectory(${dir})
  endif()
endforeach()
