# cograsp_messages: the DDS topic types, generated from idl/*.idl by fastddsgen
# at build time (never committed). Headers: #include <cograsp/msg/TrialSpec.h>,
# <cograsp/msg/TrialSpecPubSubTypes.h>; C++ namespace cograsp::msg; DDS type
# names follow ROS 2 (cograsp::msg::dds_::TrialSpec_) through -typeros2.
find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)

set(COGRASP_IDL_FILES
  Common AgentStatus TrialSpec Hypotheses ExecutedGrasp Observation TrialResult)
set(gen_root ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(gen_dir ${gen_root}/cograsp/msg)
file(MAKE_DIRECTORY ${gen_dir})

# One fastddsgen run for every file: it also regenerates the files an IDL
# includes, so separate runs per file would race on Common.*.
# -t: its preprocessed copies of the IDL files (NAME.idl.cc) go to this tree's
# own directory; by default they are /tmp/NAME.idl.cc, shared with every other
# tree's fastddsgen run (run_tests.sh builds three trees at once).
set(gen_tmp ${CMAKE_CURRENT_BINARY_DIR}/fastddsgen-tmp)
file(MAKE_DIRECTORY ${gen_tmp})
set(idl_files)
set(generated_sources)
foreach(name ${COGRASP_IDL_FILES})
  list(APPEND idl_files ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl)
  list(APPEND generated_sources
    ${gen_dir}/${name}.h ${gen_dir}/${name}.cxx
    ${gen_dir}/${name}PubSubTypes.h ${gen_dir}/${name}PubSubTypes.cxx)
endforeach()
add_custom_command(
  OUTPUT ${generated_sources}
  COMMAND ${FASTDDSGEN_EXECUTABLE} -typeros2 -replace -t ${gen_tmp}
          -I ${CMAKE_CURRENT_SOURCE_DIR} -d ${gen_dir} ${idl_files}
  DEPENDS ${idl_files}
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "fastddsgen -typeros2: ${COGRASP_IDL_FILES}"
  VERBATIM)

# Generated code: built without cograsp_warnings (not ours to fix).
add_library(cograsp_messages STATIC ${generated_sources})
target_include_directories(cograsp_messages SYSTEM PUBLIC $<BUILD_INTERFACE:${gen_root}>)
target_link_libraries(cograsp_messages PUBLIC fastrtps fastcdr)
target_compile_options(cograsp_messages PRIVATE -w)
