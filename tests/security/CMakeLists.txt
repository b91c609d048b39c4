# DDS Security with real processes (docs/security.md): keystores, credentials,
# outsiders (Fast DDS and Cyclone DDS), forged senders and packet captures.
# Domains 200..215. Needs openssl and tcpdump (root or CAP_NET_RAW for the
# capture).
add_executable(security_peer security_peer.cc)
target_link_libraries(security_peer PRIVATE cograsp_dds)
cograsp_warnings(security_peer)

cograsp_gtest(test_security SOURCES test_security.cc
              LIBS cograsp_test_support nlohmann_json::nlohmann_json LABELS integration)
target_compile_definitions(test_security PRIVATE
  SECURITY_PEER="$<TARGET_FILE:security_peer>"
  COGRASP_AGENT="$<TARGET_FILE:cograsp-agent>"
  COGRASP_REFEREE="$<TARGET_FILE:cograsp-referee>"
  COGRASP_PLAN="$<TARGET_FILE:cograsp-plan>"
  COGRASP_WATCH="$<TARGET_FILE:cograsp-watch>"
  COGRASP_BUILD_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(test_security security_peer cograsp-agent cograsp-referee cograsp-plan cograsp-watch)
# The Cyclone DDS outsider (tests/integration/cyclone, built when Debian's
# cyclonedds-dev is installed; its test is left out otherwise).
if(TARGET cyclone_read_trial_result)
  target_compile_definitions(test_security PRIVATE
    CYCLONE_PEER="$<TARGET_FILE:cyclone_read_trial_result>")
  add_dependencies(test_security cyclone_read_trial_result)
endif()
