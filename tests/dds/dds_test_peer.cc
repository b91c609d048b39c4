// Helper process for the DDS tests and the latency benchmark.
//   dds_test_peer status DOMAIN TRANSPORT AGENT_ID LEASE_MS
//     publishes one AgentStatus (READY) for AGENT_ID with a liveliness lease,
//     then waits for SIGINT/SIGTERM and exits cleanly (code 0).
//   dds_test_peer echo DOMAIN TRANSPORT
//     echoes every Observation on rt/cograsp/bench_ping to rt/cograsp/bench_pong
//     until SIGINT/SIGTERM.
// Prints "ready" on stdout once its endpoints exist.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "cograsp/dds/participant.h"
#include "cograsp/dds/qos.h"
#include "cograsp/dds/reader.h"
#include "cograsp/dds/shutdown.h"
#include "cograsp/dds/waitset.h"
#include "cograsp/dds/writer.h"

namespace cograsp {
namespace {

using namespace std::chrono_literals;

int RunStatus(dds::Participant& participant, const dds::ShutdownSignal& shutdown,
              const std::string& agent_id, std::chrono::milliseconds lease) {
  dds::Writer<msg::AgentStatus> writer(participant, dds::StatusQos(lease));
  msg::AgentStatus status;
  status.agent_id(agent_id);
  status.hand_id("test_hand");
  status.state(msg::AGENT_READY);
  status.message("pid " + std::to_string(::getpid()));
  if (!writer.Write(status)) return 1;
  std::cout << "ready" << std::endl;
  while (!shutdown.WaitFor(1000ms)) {
  }
  return 0;
}

int RunEcho(dds::Participant& participant, const dds::ShutdownSignal& shutdown) {
  dds::TopicQos qos;  // reliable, volatile, keep-all
  dds::Reader<msg::Observation> ping(participant, "rt/cograsp/bench_ping", qos);
  dds::Writer<msg::Observation> pong(participant, "rt/cograsp/bench_pong", qos);
  dds::WaitSet waits(participant, ping);
  std::cout << "ready" << std::endl;
  while (!shutdown.requested()) {
    if (auto sample = dds::TakeWithin(waits, ping, 100ms)) {
      if (!pong.Write(*sample)) return 1;
    }
  }
  return 0;
}

}  // namespace

int Main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: dds_test_peer status|echo DOMAIN TRANSPORT [AGENT_ID LEASE_MS]\n";
    return 2;
  }
  try {
    const std::string mode = argv[1];
    dds::ShutdownSignal shutdown;
    dds::ParticipantOptions options;
    options.domain_id = std::stoi(argv[2]);
    options.transport = dds::ParseTransport(argv[3]);
    options.name = "dds_test_peer";
    dds::Participant participant(options);
    auto interrupt = shutdown.OnRequest([&] { participant.Interrupt(); });
    if (mode == "status" && argc == 6) {
      return RunStatus(participant, shutdown, argv[4], std::chrono::milliseconds(std::stoi(argv[5])));
    }
    if (mode == "echo") return RunEcho(participant, shutdown);
    std::cerr << "dds_test_peer: unknown mode " << mode << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "dds_test_peer: " << error.what() << "\n";
    return 2;
  }
}

}  // namespace cograsp

int main(int argc, char** argv) { return cograsp::Main(argc, argv); }
