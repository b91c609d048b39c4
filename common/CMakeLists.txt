# common/ is split into libraries by concern; see common/README.md.
# Dependency order (no cycles): model, plot -> planning -> dds.
foreach(lib model plot planning experiment dds)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt)
    if(lib STREQUAL "dds" AND NOT COGRASP_BUILD_DDS)
      continue()
    endif()
    add_subdirectory(${lib})
  endif()
endforeach()
