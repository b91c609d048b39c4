// Round-trip latency over DDS between this process and an echo child process
// (dds_test_peer echo): median and 90th percentile of N ping-pongs of an
// Observation, for the chosen transport.
//   bench_dds_latency [--transport default|udp] [--samples N] [--domain D]
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "cograsp/dds/participant.h"
#include "cograsp/dds/reader.h"
#include "cograsp/dds/waitset.h"
#include "cograsp/dds/writer.h"
#include "peer_process.h"

namespace cograsp {
namespace {

using namespace std::chrono_literals;

struct Options {
  dds::Transport transport = dds::Transport::kDefault;
  int samples = 1000;
  int domain_id = 185;
};

Options Parse(int argc, char** argv) {
  Options options;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--transport") {
      options.transport = dds::ParseTransport(argv[i + 1]);
    } else if (flag == "--samples") {
      options.samples = std::stoi(argv[i + 1]);
    } else if (flag == "--domain") {
      options.domain_id = std::stoi(argv[i + 1]);
    } else {
      throw std::invalid_argument("unknown option " + flag);
    }
  }
  return options;
}

double Percentile(std::vector<double> values, double fraction) {
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(fraction * (values.size() - 1))];
}

}  // namespace

int Main(int argc, char** argv) {
  try {
    const Options options = Parse(argc, argv);
    dds::ParticipantOptions participant_options;
    participant_options.domain_id = options.domain_id;
    participant_options.transport = options.transport;
    participant_options.name = "bench_dds_latency";
    dds::Participant participant(participant_options);
    dds::TopicQos qos;  // reliable, volatile, keep-all
    dds::Writer<msg::Observation> ping(participant, "rt/cograsp/bench_ping", qos);
    dds::Reader<msg::Observation> pong(participant, "rt/cograsp/bench_pong", qos);
    dds::WaitSet waits(participant, pong);
    dds::testing::PeerProcess echo(
        {"echo", std::to_string(options.domain_id), dds::ToString(options.transport)}, 30s);
    if (!echo.ready() || !ping.WaitForReaders(1, 30s) || !pong.WaitForWriters(1, 30s)) {
      std::cerr << "bench_dds_latency: echo peer did not come up\n";
      return 1;
    }
    msg::Observation observation;
    observation.trial_id("bench");
    observation.observed_agent("a1");
    observation.pose_op().position({0.1, 0.2, 0.3});
    std::vector<double> round_trip_us;
    for (int i = 0; i < options.samples + 10; ++i) {
      observation.recipient(std::to_string(i));
      const auto start = std::chrono::steady_clock::now();
      if (!ping.Write(observation)) return 1;
      auto back = dds::TakeWithin(waits, pong, 10s);
      const auto stop = std::chrono::steady_clock::now();
      if (!back || back->recipient() != observation.recipient()) {
        std::cerr << "bench_dds_latency: lost echo " << i << "\n";
        return 1;
      }
      if (i >= 10) {  // skip warm-up
        round_trip_us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
      }
    }
    echo.Signal(SIGTERM);
    echo.Wait(10s);
    std::printf("transport=%s samples=%d round-trip median=%.1f us p90=%.1f us\n",
                dds::ToString(options.transport).c_str(), options.samples,
                Percentile(round_trip_us, 0.5), Percentile(round_trip_us, 0.9));
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "bench_dds_latency: " << error.what() << "\n";
    return 2;
  }
}

}  // namespace cograsp

int main(int argc, char** argv) { return cograsp::Main(argc, argv); }
