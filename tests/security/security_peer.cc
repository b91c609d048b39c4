// Helper process for the DDS Security tests (tests/security/test_security.cc).
//   security_peer spy DOMAIN [KEYSTORE ENCLAVE]
//     a participant outside the team (plain Fast DDS, or enrolled in a foreign
//     keystore): reads every cograsp topic and, every 200 ms, injects a trial
//     spec, an agent status and an observation. On SIGTERM it prints
//     "read N matched M" (samples received, endpoints it ever matched) and exits 0.
//   security_peer forge DOMAIN KEYSTORE
//     enrolled as a1: publishes an Observation claiming to come from a2, then
//     one from a1 (both to recipient a3); prints "sent", waits for SIGTERM.
//   security_peer listen DOMAIN KEYSTORE
//     enrolled as a3: prints "observed <observed_agent>" for every Observation.
// Each prints "ready" once its endpoints exist.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cograsp/dds/participant.h"
#include "cograsp/dds/qos.h"
#include "cograsp/dds/reader.h"
#include "cograsp/dds/security.h"
#include "cograsp/dds/shutdown.h"
#include "cograsp/dds/writer.h"

namespace cograsp {
namespace {

using namespace std::chrono_literals;

// Readers of every topic, counting what they receive from other participants
// (the spy's own writers match its own readers too).
struct Spy {
  explicit Spy(dds::Participant& p)
      : own(p.native().guid().guidPrefix),
        spec(p, dds::TrialSpecQos()),
        status(p, dds::StatusQos()),
        hypotheses(p, dds::ReliableQos()),
        executed(p, dds::ReliableQos()),
        observation(p, dds::ReliableQos()),
        result(p, dds::ResultQos()) {}
  template <class T>
  std::size_t Foreign(const std::vector<dds::Sample<T>>& samples) const {
    std::size_t count = 0;
    for (const auto& sample : samples) {
      bool mine = true;
      for (std::size_t i = 0; i < own.size; ++i) mine = mine && sample.meta.writer[i] == own.value[i];
      if (!mine) ++count;
    }
    return count;
  }
  std::size_t Drain() {
    return Foreign(spec.TakeAll()) + Foreign(status.TakeAll()) + Foreign(hypotheses.TakeAll()) +
           Foreign(executed.TakeAll()) + Foreign(observation.TakeAll()) +
           Foreign(result.TakeAll());
  }
  // Writers matched, less the spy's own writer on spec, status and observation.
  std::size_t Matched() const {
    auto less_own = [](std::size_t n) { return n > 0 ? n - 1 : 0; };
    return less_own(spec.matched_writers()) + less_own(status.matched_writers()) +
           hypotheses.matched_writers() + executed.matched_writers() +
           less_own(observation.matched_writers()) + result.matched_writers();
  }
  eprosima::fastrtps::rtps::GuidPrefix_t own;
  dds::Reader<msg::TrialSpec> spec;
  dds::Reader<msg::AgentStatus> status;
  dds::Reader<msg::Hypotheses> hypotheses;
  dds::Reader<msg::ExecutedGrasp> executed;
  dds::Reader<msg::Observation> observation;
  dds::Reader<msg::TrialResult> result;
};

int RunSpy(dds::Participant& participant, const dds::ShutdownSignal& shutdown) {
  Spy spy(participant);
  dds::Writer<msg::TrialSpec> spec_writer(participant, dds::TrialSpecQos());
  dds::Writer<msg::AgentStatus> status_writer(participant, dds::StatusQos());
  dds::Writer<msg::Observation> observation_writer(participant, dds::ReliableQos());
  msg::TrialSpec spec;
  spec.trial_id("intruder-trial");
  msg::AgentStatus status;
  status.agent_id("a1");
  status.state(msg::AGENT_FAILED);
  status.message("intruder");
  msg::Observation observation;
  observation.trial_id("intruder-trial");
  observation.observed_agent("a1");
  observation.recipient("a2");
  // Each writer first matches the spy's own reader: from then on, a count
  // above one is someone else.
  if (!spec_writer.WaitForReaders(1, 30s) || !status_writer.WaitForReaders(1, 30s) ||
      !observation_writer.WaitForReaders(1, 30s)) {
    std::cerr << "security_peer: the spy's own readers did not match" << std::endl;
    return 1;
  }
  std::cout << "ready" << std::endl;
  std::size_t read = 0, matched = 0;
  while (!shutdown.WaitFor(200ms)) {
    (void)spec_writer.Write(spec);
    (void)status_writer.Write(status);
    (void)observation_writer.Write(observation);
    read += spy.Drain();
    matched = std::max(matched, spy.Matched() + spec_writer.matched_readers() - 1 +
                                    status_writer.matched_readers() - 1 +
                                    observation_writer.matched_readers() - 1);
  }
  read += spy.Drain();
  std::cout << "read " << read << " matched " << matched << std::endl;
  return 0;
}

int RunForge(dds::Participant& participant, const dds::ShutdownSignal& shutdown) {
  dds::Writer<msg::Observation> writer(participant, dds::ReliableQos());
  std::cout << "ready" << std::endl;
  if (!writer.WaitForReaders(1, 60s)) {
    std::cerr << "security_peer: no reader matched" << std::endl;
    return 1;
  }
  for (const char* claimed : {"a2", "a1"}) {
    msg::Observation observation;
    observation.trial_id("forged-trial");
    observation.observed_agent(claimed);
    observation.recipient("a3");
    if (!writer.Write(observation)) return 1;
  }
  if (!writer.WaitForAcknowledgments(30s)) return 1;
  std::cout << "sent" << std::endl;
  while (!shutdown.WaitFor(1000ms)) {
  }
  return 0;
}

int RunListen(dds::Participant& participant, const dds::ShutdownSignal& shutdown) {
  dds::Reader<msg::Observation> reader(participant, dds::ReliableQos());
  std::cout << "ready" << std::endl;
  while (!shutdown.requested()) {
    if (auto sample = reader.Take(200ms)) {
      std::cout << "observed " << sample->observed_agent() << std::endl;
    }
  }
  return 0;
}

}  // namespace

int Main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: security_peer spy|forge|listen DOMAIN [KEYSTORE [ENCLAVE]]\n";
    return 2;
  }
  try {
    const std::string mode = argv[1];
    dds::ParticipantOptions options;
    options.domain_id = std::stoi(argv[2]);
    options.name = "security_peer_" + mode;
    if (mode == "spy" && argc == 4) {
      std::cerr << "security_peer: spy needs KEYSTORE and ENCLAVE, or neither\n";
      return 2;
    }
    if (argc >= 4) {
      options.security.keystore = argv[3];
      options.security.enclave = mode == "forge" ? "a1" : mode == "listen" ? "a3" : argv[4];
      if (auto problem = dds::CheckEnclave(options.security)) {
        std::cerr << "security_peer: " << *problem << "\n";
        return 2;
      }
    }
    dds::ShutdownSignal shutdown;
    dds::Participant participant(options);
    auto interrupt = shutdown.OnRequest([&] { participant.Interrupt(); });
    if (mode == "spy") return RunSpy(participant, shutdown);
    if (mode == "forge" && argc == 4) return RunForge(participant, shutdown);
    if (mode == "listen" && argc == 4) return RunListen(participant, shutdown);
    std::cerr << "security_peer: bad arguments for " << mode << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "security_peer: " << error.what() << "\n";
    return 2;
  }
}

}  // namespace cograsp

int main(int argc, char** argv) { return cograsp::Main(argc, argv); }
