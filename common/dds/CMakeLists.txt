# cograsp_dds: DDS plumbing (participants, typed writers/readers, QoS, shutdown).
# Depends on the generated messages, Fast DDS, OpenSSL (credential checks) and Eigen only;
# never on planning code.
find_package(OpenSSL REQUIRED)
add_library(cograsp_dds
  src/participant.cc
  src/endpoint.cc
  src/waitset.cc
  src/qos.cc
  src/shutdown.cc
  src/pose.cc
  src/security.cc
  src/handshakes.cc)
target_include_directories(cograsp_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cograsp_dds PUBLIC cograsp_messages fastrtps fastcdr Eigen3::Eigen Threads::Threads
  PRIVATE OpenSSL::Crypto)
cograsp_warnings(cograsp_dds)
