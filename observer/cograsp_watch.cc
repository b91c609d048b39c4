// cograsp-watch: a read-only DDS participant that shows trials as they run on a
// local web page (http://127.0.0.1:PORT, server-sent events). See observer/README.md.
//
// It has readers only, no writer: agents and the referee never hear from it. It
// reads the stable typed fields of the messages (agent_id, state, trial_id, the
// hypotheses sequence, pose_op, choices), so that it does not depend on the
// JSON payloads.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <iostream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <httplib.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cograsp/dds/participant.h"
#include "cograsp/dds/qos.h"
#include "cograsp/dds/reader.h"
#include "cograsp/dds/security.h"
#include "cograsp/dds/shutdown.h"
#include "cograsp/dds/waitset.h"
#include "cograsp/logging/cli.h"
#include "cograsp_watch_page.h"

namespace cograsp {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

// Every event so far, in arrival order; HTTP streams wait on it.
class EventLog {
 public:
  void Add(json event) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      event["seq"] = events_.size();
      event["t"] = std::chrono::duration<double>(Clock::now() - start_).count();
      events_.push_back(event.dump());
    }
    changed_.notify_all();
  }
  // Events from index @p from on, waiting up to @p timeout for one when none is new.
  std::vector<std::string> Since(std::size_t from, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait_for(lock, timeout, [&] { return events_.size() > from || closed_; });
    if (from >= events_.size()) return {};
    return std::vector<std::string>(events_.begin() + static_cast<std::ptrdiff_t>(from),
                                    events_.end());
  }
  std::string All() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string out = "[";
    for (std::size_t i = 0; i < events_.size(); ++i) out += (i ? "," : "") + events_[i];
    return out + "]";
  }
  void Close() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
    }
    changed_.notify_all();
  }
  bool closed() {
    std::lock_guard<std::mutex> lock(mutex_);
    return closed_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::string> events_;
  bool closed_ = false;
  const Clock::time_point start_ = Clock::now();
};

const char* StateName(int state) {
  static const char* kNames[] = {"starting",     "idle",     "preplanning", "ready",
                                 "postplanning", "executed", "failed",      "shutdown"};
  return state >= 0 && state < 8 ? kNames[state] : "unknown";
}

json Pose(const msg::Pose& pose) {
  return {pose.position()[0],    pose.position()[1],    pose.position()[2],   pose.orientation()[0],
          pose.orientation()[1], pose.orientation()[2], pose.orientation()[3]};
}

// The DDS side: every reader, drained into the log whenever anything arrives.
class Watcher {
 public:
  Watcher(const dds::ParticipantOptions& options, std::chrono::milliseconds lease, EventLog* log)
      : participant_(options),
        status_(participant_, dds::StatusQos(lease)),
        spec_(participant_, dds::TrialSpecQos()),
        hypotheses_(participant_, dds::ReliableQos()),
        // Under DDS Security only the referee may read the executed grasps.
        executed_(options.security.enabled() ? nullptr
                                             : std::make_unique<dds::Reader<msg::ExecutedGrasp>>(
                                                   participant_, dds::ReliableQos())),
        observations_(participant_, dds::ReliableQos()),
        results_(participant_, dds::ResultQos()),
        news_(participant_, status_, spec_, hypotheses_, observations_, results_),
        log_(log) {
    news_.AttachLosses(status_);
    if (executed_) news_.Attach(*executed_);
  }

  void Interrupt() { participant_.Interrupt(); }

  // Until interrupted (empty result) or, with DDS Security, until a handshake
  // with a cograsp participant has been pending for dds::kHandshakeStall (their
  // names): take everything, wait for news (at most a second).
  // Stalls are looked for only when @p may_rejoin.
  std::vector<std::string> Run(bool may_rejoin) {
    while (!participant_.interrupted()) {
      Drain();
      news_.Wait(dds::kStallCheck);
      if (!may_rejoin || participant_.interrupted()) continue;
      std::vector<std::string> stalled =
          participant_.StalledHandshakes(dds::kHandshakeStall, "cograsp-");
      if (!stalled.empty()) return stalled;
    }
    return {};
  }

 private:
  void Drain() {
    for (auto& s : status_.TakeAll()) {
      const msg::AgentStatus& m = s.data;
      log_->Add({{"type", "status"},
                 {"agent_id", m.agent_id()},
                 {"hand", m.hand_id()},
                 {"state", StateName(static_cast<int>(m.state()))},
                 {"trial_id", m.trial_id()}});
    }
    while (auto lost = status_.TakeWriterLost()) {
      if (lost->last_sample) {
        log_->Add({{"type", "lost"},
                   {"agent_id", lost->last_sample->agent_id()},
                   {"trial_id", lost->last_sample->trial_id()}});
      }
    }
    for (auto& s : spec_.TakeAll()) {
      log_->Add({{"type", "trial"}, {"trial_id", s.data.trial_id()}});
    }
    for (auto& s : hypotheses_.TakeAll()) {
      const msg::Hypotheses& m = s.data;
      json poses = json::array();
      for (const msg::Hypothesis& h : m.hypotheses()) poses.push_back(Pose(h.pose_op()));
      log_->Add({{"type", "hypotheses"},
                 {"agent_id", m.agent_id()},
                 {"trial_id", m.trial_id()},
                 {"count", m.hypotheses().size()},
                 {"poses", poses}});
    }
    for (auto& s : executed_ ? executed_->TakeAll() : decltype(executed_->TakeAll()){}) {
      const msg::ExecutedGrasp& m = s.data;
      log_->Add({{"type", "executed"},
                 {"agent_id", m.agent_id()},
                 {"trial_id", m.trial_id()},
                 {"index", m.hypothesis_index()},
                 {"pose", Pose(m.pose_op())}});
    }
    for (auto& s : observations_.TakeAll()) {
      const msg::Observation& m = s.data;
      log_->Add({{"type", "observation"},
                 {"trial_id", m.trial_id()},
                 {"observed", m.observed_agent()},
                 {"recipient", m.recipient()},
                 {"pose", Pose(m.pose_op())}});
    }
    for (auto& s : results_.TakeAll()) {
      const msg::TrialResult& m = s.data;
      log_->Add({{"type", "result"},
                 {"trial_id", m.trial_id()},
                 {"status", m.status()},
                 {"reason", m.reason()},
                 {"agent_ids", m.agent_ids()},
                 {"choices", m.choices()},
                 {"go_choices", m.go_choices()}});
    }
  }

  dds::Participant participant_;
  dds::Reader<msg::AgentStatus> status_;
  dds::Reader<msg::TrialSpec> spec_;
  dds::Reader<msg::Hypotheses> hypotheses_;
  std::unique_ptr<dds::Reader<msg::ExecutedGrasp>> executed_;  // null under security
  dds::Reader<msg::Observation> observations_;
  dds::Reader<msg::TrialResult> results_;
  dds::WaitSet news_;  // after the readers: destroyed before them
  EventLog* log_;
};

}  // namespace
}  // namespace cograsp

int main(int argc, char** argv) {
  cograsp::ConfigureLogging("cograsp-watch");
  CLI::App app{"cograsp-watch: watch cograsp trials over DDS in a web page (read-only)"};
  int domain = 0, port = 8765;
  double lease_s = 2.0;
  std::string transport = "default";
  app.add_option("--domain", domain, "DDS domain id (0..232)")->check(CLI::Range(0, 232));
  app.add_option("--port", port, "HTTP port on 127.0.0.1 (0: any free port)")
      ->check(CLI::Range(0, 65535));
  app.add_option("--transport", transport, "default | udp (no shared memory)");
  app.add_option("--lease", lease_s, "agents' liveliness lease in seconds")
      ->check(CLI::PositiveNumber);
  std::string keystore;
  app.add_option("--security", keystore,
                 "DDS Security keystore (enclave \"watch\", read-only; default: "
                 "$COGRASP_SECURITY_KEYSTORE)");
  std::string log_level;
  cograsp::AddLogLevelOption(app, &log_level);
  if (const auto code = cograsp::ParseCommandLine(app, argc, argv, log_level)) return *code;
  if (auto problem = cograsp::dds::EnableSecurity(keystore, "watch")) {
    spdlog::error("{}", *problem);
    return 2;
  }
  try {
    cograsp::dds::ShutdownSignal shutdown;
    cograsp::dds::ParticipantOptions options;
    options.domain_id = domain;
    options.transport = cograsp::dds::ParseTransport(transport);
    options.name = "cograsp-watch";
    cograsp::EventLog log;
    const std::chrono::milliseconds lease(static_cast<long>(lease_s * 1000));
    // The current watcher; replaced when it reports a stalled handshake.
    std::mutex watcher_mutex;
    auto watcher = std::make_unique<cograsp::Watcher>(options, lease, &log);

    httplib::Server server;
    server.Get("/", [](const httplib::Request&, httplib::Response& res) {
      res.set_content(cograsp::kWatchPage, "text/html; charset=utf-8");
    });
    server.Get("/state", [&](const httplib::Request&, httplib::Response& res) {
      res.set_content(log.All(), "application/json");
    });
    // Server-sent events: every event so far, then each new one; a comment line
    // every second keeps the stream alive and notices a closed client.
    server.Get("/events", [&](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-cache");
      auto next = std::make_shared<std::size_t>(0);
      res.set_chunked_content_provider("text/event-stream", [&log, next](std::size_t,
                                                                         httplib::DataSink& sink) {
        if (log.closed()) {
          sink.done();
          return true;
        }
        const std::vector<std::string> events = log.Since(*next, std::chrono::milliseconds(1000));
        std::string chunk = events.empty() ? ": keep-alive\n\n" : "";
        for (const std::string& e : events) chunk += "data: " + e + "\n\n";
        *next += events.size();
        return sink.write(chunk.data(), chunk.size());
      });
    });
    const int bound = port == 0 ? server.bind_to_any_port("127.0.0.1") : port;
    if (port != 0 && !server.bind_to_port("127.0.0.1", port)) {
      spdlog::error("cannot listen on 127.0.0.1:{}", port);
      return 1;
    }
    if (bound < 0) {
      spdlog::error("cannot listen on 127.0.0.1");
      return 1;
    }
    // The address on stdout (one line), for users and launch scripts.
    std::cout << "http://127.0.0.1:" << bound << "/" << std::endl;
    spdlog::info("watching DDS domain {} at http://127.0.0.1:{}/", domain, bound);
    std::thread http([&server] { server.listen_after_bind(); });
    auto stop = shutdown.OnRequest([&] {
      {
        std::lock_guard<std::mutex> lock(watcher_mutex);
        watcher->Interrupt();
      }
      log.Close();
      server.stop();
    });
    for (int rejoins = 0;; ++rejoins) {
      const std::vector<std::string> stalled = watcher->Run(rejoins < cograsp::dds::kMaxRejoins);
      if (stalled.empty()) break;
      spdlog::info("{}", cograsp::dds::RejoinLine(stalled, rejoins + 1));
      std::lock_guard<std::mutex> lock(watcher_mutex);
      watcher.reset();
      watcher = std::make_unique<cograsp::Watcher>(options, lease, &log);
      if (shutdown.requested()) watcher->Interrupt();  // a signal during the swap
    }
    log.Close();
    server.stop();
    http.join();
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
