# common/ is split into libraries by concern; see common/README.md.
# Dependency order (no cycles): config -> quality -> model -> planning -> experiment
# (config and logging, a leaf every program may use, are added by the top-level
# CMakeLists.txt, before quality);
# dds (messages only) and planning -> protocol -> agent, observer; plot is a leaf;
# figures (pictures of a trial) joins planning and plot for cograsp-plan and experiment.
foreach(lib model plot planning figures replay experiment dds protocol)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt)
    if((lib STREQUAL "dds" OR lib STREQUAL "protocol") AND NOT COGRASP_BUILD_DDS)
      continue()
    endif()
    add_subdirectory(${lib})
  endif()
endforeach()
