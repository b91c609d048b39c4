# Tests of the DDS layer (idl/ messages and common/dds). Tests that open real
# DDS participants are labelled `integration`; each uses its own domain ids
# (tests/dds owns domains 150..189) so they can run side by side.

# Helper child process (status writer / echo peer) for the process-level tests
# and the latency benchmark.
add_executable(dds_test_peer dds_test_peer.cc)
target_link_libraries(dds_test_peer PRIVATE cograsp_dds)
cograsp_warnings(dds_test_peer)

cograsp_gtest(test_dds_messages SOURCES test_dds_messages.cc LIBS cograsp_dds)
cograsp_gtest(test_dds_shutdown SOURCES test_dds_shutdown.cc LIBS cograsp_dds)
cograsp_gtest(test_dds_pose SOURCES test_dds_pose.cc LIBS cograsp_dds)

# The peer's launcher, compiled once for the tests and the benchmark that use it.
add_library(cograsp_dds_peer_process OBJECT peer_process.cc)
target_link_libraries(cograsp_dds_peer_process PUBLIC cograsp_dds cograsp_test_support)
target_compile_definitions(cograsp_dds_peer_process PRIVATE
  DDS_TEST_PEER="$<TARGET_FILE:dds_test_peer>")
add_dependencies(cograsp_dds_peer_process dds_test_peer)
cograsp_warnings(cograsp_dds_peer_process)

foreach(name test_dds_pubsub test_dds_liveliness test_dds_udp test_dds_profiles)
  cograsp_gtest(${name} SOURCES ${name}.cc $<TARGET_OBJECTS:cograsp_dds_peer_process>
                LIBS cograsp_dds cograsp_test_support LABELS integration)
  target_compile_definitions(${name} PRIVATE DDS_TEST_PEER="$<TARGET_FILE:dds_test_peer>")
  add_dependencies(${name} dds_test_peer)
endforeach()

# Round-trip latency, default vs udp transport (see common/dds/README.md): a
# benchmark program, built with the others (COGRASP_BUILD_BENCHMARKS).
if(COGRASP_BUILD_BENCHMARKS)
  add_executable(bench_dds_latency bench_dds_latency.cc $<TARGET_OBJECTS:cograsp_dds_peer_process>)
  target_link_libraries(bench_dds_latency PRIVATE cograsp_dds cograsp_test_support)
  target_compile_definitions(bench_dds_latency PRIVATE DDS_TEST_PEER="$<TARGET_FILE:dds_test_peer>")
  add_dependencies(bench_dds_latency dds_test_peer)
  cograsp_warnings(bench_dds_latency)
endif()

# Conversions between the planning types and the messages (no DDS participants).
cograsp_gtest(test_protocol_convert SOURCES test_protocol_convert.cc
              LIBS cograsp_protocol cograsp_test_support)

cograsp_gtest(test_referee_resume SOURCES test_referee_resume.cc
              LIBS cograsp_protocol cograsp_test_support)

# What the agent and referee accept from the wire (no DDS participants).
cograsp_gtest(test_wire_check SOURCES test_wire_check.cc LIBS cograsp_protocol)

# Which agents hear which (no DDS participants).
cograsp_gtest(test_hearing SOURCES test_hearing.cc LIBS cograsp_protocol)

# The handshake table that tells a stalled DDS Security handshake (no DDS participants).
cograsp_gtest(test_handshakes SOURCES test_handshakes.cc LIBS cograsp_dds)
# Compiled alone, not in the unity batch of this directory's unit tests
# (COGRASP_UNITY_BUILD, cmake/CograspHelpers.cmake): its file-local Case and Event
# are also test_wire_check.cc's and test_hearing.cc's.
set_source_files_properties(test_handshakes.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
