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
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cograsp/dds/participant.h"
#include "cograsp/dds/qos.h"
#include "cograsp/dds/reader.h"
#include "cograsp/dds/security.h"
#include "cograsp/dds/shutdown.h"
#include "cograsp/dds/waitset.h"
#include "cograsp/dds/writer.h"

namespace cograsp {
namespace {

using namespace std::chrono_literals;

// An endpoint the participant may create: a foreign-CA spy is enrolled in a
// role of its own keystore, whose permissions refuse some topics.
template <class Endpoint>
std::unique_ptr<Endpoint> TryMake(dds::Participant& p, const dds::TopicQos& qos) {
  try {
    return std::make_unique<Endpoint>(p, qos);
  } catch (const std::runtime_error& refused) {
    std::cerr << "security_peer: " << refused.what() << " (refused by its own permissions)\n";
    return nullptr;
  }
}

bool Mine(const eprosima::fastrtps::rtps::GuidPrefix_t& own, const dds::WriterHandle& writer) {
  for (std::size_t i = 0; i < own.size; ++i) {
    if (writer[i] != own.value[i]) return false;
  }
  return true;
}

// One topic: a reader counting samples from other participants and, where
// allowed, a writer injecting `fake`. The spy's own writer matches its own
// reader: it waits for that match, then counts every further match.
template <class T>
struct Tap {
  Tap(dds::Participant& p, const dds::TopicQos& qos, std::optional<T> fake)
      : own(p.native().guid().guidPrefix), reader(TryMake<dds::Reader<T>>(p, qos)),
        fake(std::move(fake)) {
    if (this->fake) writer = TryMake<dds::Writer<T>>(p, qos);
  }
  bool WaitForSelf() const {
    if (!reader || !writer) return true;
    return writer->WaitForReaders(1, std::chrono::seconds(30)) &&
           reader->WaitForWriters(1, std::chrono::seconds(30));
  }
  void Inject() {
    if (writer) (void)writer->Write(*fake);
  }
  std::size_t Drain() {
    std::size_t count = 0;
    if (reader) {
      for (const auto& sample : reader->TakeAll()) count += Mine(own, sample.meta.writer) ? 0 : 1;
    }
    return count;
  }
  std::size_t Matched() const {
    const std::size_t self = reader && writer ? 1 : 0;
    std::size_t n = 0;
    if (reader) n += reader->matched_writers() - std::min(self, reader->matched_writers());
    if (writer) n += writer->matched_readers() - std::min(self, writer->matched_readers());
    return n;
  }
  eprosima::fastrtps::rtps::GuidPrefix_t own;
  std::unique_ptr<dds::Reader<T>> reader;
  std::unique_ptr<dds::Writer<T>> writer;
  std::optional<T> fake;
};

int RunSpy(dds::Participant& participant, const dds::ShutdownSignal& shutdown) {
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
  Tap<msg::TrialSpec> spec_tap(participant, dds::TrialSpecQos(), spec);
  Tap<msg::AgentStatus> status_tap(participant, dds::StatusQos(), status);
  Tap<msg::Hypotheses> hypotheses_tap(participant, dds::ReliableQos(), std::nullopt);
  Tap<msg::ExecutedGrasp> executed_tap(participant, dds::ReliableQos(), std::nullopt);
  Tap<msg::Observation> observation_tap(participant, dds::ReliableQos(), observation);
  Tap<msg::TrialResult> result_tap(participant, dds::ResultQos(), std::nullopt);
  if (!spec_tap.WaitForSelf() || !status_tap.WaitForSelf() || !observation_tap.WaitForSelf()) {
    std::cerr << "security_peer: the spy's own endpoints did not match" << std::endl;
    return 1;
  }
  auto drain = [&] {
    return spec_tap.Drain() + status_tap.Drain() + hypotheses_tap.Drain() + executed_tap.Drain() +
           observation_tap.Drain() + result_tap.Drain();
  };
  auto matched = [&] {
    return spec_tap.Matched() + status_tap.Matched() + hypotheses_tap.Matched() +
           executed_tap.Matched() + observation_tap.Matched() + result_tap.Matched();
  };
  std::cout << "ready" << std::endl;
  std::size_t read = 0, most_matched = 0;
  while (!shutdown.WaitFor(200ms)) {
    spec_tap.Inject();
    status_tap.Inject();
    observation_tap.Inject();
    read += drain();
    most_matched = std::max(most_matched, matched());
  }
  read += drain();
  std::cout << "read " << read << " matched " << most_matched << std::endl;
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
  dds::WaitSet waits(participant, reader);
  std::cout << "ready" << std::endl;
  while (!shutdown.requested()) {
    if (auto sample = dds::TakeWithin(waits, reader, 200ms)) {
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
