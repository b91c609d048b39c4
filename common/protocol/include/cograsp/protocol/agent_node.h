#pragma once
/// @file The agent process's protocol (DESIGN §8): one robot with only its own
/// hand, serving trials announced by a referee and talking to the other agents
/// directly through observations.

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "cograsp/dds/participant.h"
#include "cograsp/dds/qos.h"
#include "cograsp/dds/reader.h"
#include "cograsp/dds/shutdown.h"
#include "cograsp/dds/waitset.h"
#include "cograsp/dds/writer.h"
#include "cograsp/model/hand.h"
#include "cograsp/model/object.h"
#include "cograsp/planning/trial_cache.h"
#include "cograsp/planning/worker_pool.h"
#include "cograsp/protocol/convert.h"
#include "cograsp/protocol/hearing.h"
#include "cograsp/protocol/wire_check.h"

namespace cograsp {

/// How an agent process is configured (its command line).
struct AgentOptions {
  std::string id;                              ///< agent id (unique on the domain).
  std::string hand_path;                       ///< its hand YAML.
  int domain = 0;                              ///< DDS domain id.
  dds::Transport transport = dds::Transport::kDefault;  ///< default | udp.
  int max_trials = 0;                          ///< serve this many trials, then exit (0: no limit).
  std::chrono::milliseconds lease = dds::kDefaultStatusLease;  ///< liveliness lease.
  double idle_timeout_s = 0.0;                 ///< exit 4 after this long without a spec (0: never).
  std::string cache_dir;                       ///< keep closed grasps here across processes ("": memory only).
};

/// Exit codes of cograsp-agent.
enum AgentExit : int {
  kAgentOk = 0,          ///< served its trials, or shut down on a signal.
  kAgentBadInput = 2,    ///< bad arguments, missing hand file, duplicate id.
  kAgentIdleTimeout = 4, ///< no trial announced within idle_timeout_s.
};

/// One agent process. Owns its DDS entities (RAII); loads only its own hand.
class AgentNode {
 public:
  /// Loads the hand and joins the domain. @throws std::runtime_error naming
  /// the hand file and field when it cannot be loaded.
  AgentNode(AgentOptions options, dds::ShutdownSignal* shutdown);
  ~AgentNode();

  /// Serves trials until max_trials, a signal, or the idle time-out; returns the exit code.
  int Run();

 private:
  struct Trial;  // one trial being served.

  void JoinDomain();
  void LeaveDomain();
  bool MayRejoin() const;
  std::vector<std::string> StalledAgents() const;
  void Rejoin(const std::vector<std::string>& stalled);
  bool TestStallDrops(const dds::WriterHandle& writer, const std::string& status_of);
  void Log(const std::string& line) const;
  void PublishStatus(msg::AgentState state, const std::string& trial_id, std::uint32_t attempt,
                     const std::string& message = "",
                     const msg::DecisionReport& report = msg::DecisionReport());
  void PublishFailure(const std::string& trial_id, std::uint32_t attempt, const std::string& why);
  bool Stopping() const;
  void CloseDuplicateWindow();
  bool AwaitDuplicateWindow();
  std::chrono::steady_clock::time_point IdleWakeUp(
      std::chrono::steady_clock::time_point idle_since) const;
  void Pump();
  bool TendTeam();
  bool Abandoned(const Trial& trial) const;
  void Serve(const msg::TrialSpec& message);
  bool WaitForReadyTeam(const Trial& trial, std::chrono::steady_clock::time_point deadline);
  bool WaitForObservations(Trial* trial, std::chrono::steady_clock::time_point deadline);
  const Object& ObjectFor(const TrialSpec& spec, const std::string& checksum);

  AgentOptions options_;
  dds::ShutdownSignal* shutdown_;
  Hand hand_;
  // Wall-clock start (of the process, or of its participant after a rejoin),
  // to decide which of two same-id agents stays.
  std::int64_t started_ms_;
  bool duplicate_ = false; // an earlier-started process has this agent's id.
  // The duplicate-id window: until it closes the agent publishes nothing but
  // STARTING (it may already pre-plan a trial announced meanwhile).
  bool window_open_ = true;
  std::chrono::steady_clock::time_point window_end_;
  // Loaded files, hypotheses and first decisions, reused across the trials of
  // this process when the trial's object, hand, pre-planner, seed and N match.
  TrialCache cache_;
  WorkerPool pool_{0};
  std::unique_ptr<dds::Participant> participant_;
  dds::ShutdownSignal::Registration interrupt_on_signal_;
  std::unique_ptr<dds::Writer<msg::AgentStatus>> status_writer_;
  std::unique_ptr<dds::Writer<msg::Hypotheses>> hypotheses_writer_;
  std::unique_ptr<dds::Writer<msg::ExecutedGrasp>> executed_writer_;
  std::unique_ptr<dds::Writer<msg::Observation>> observation_writer_;
  std::unique_ptr<dds::Reader<msg::TrialSpec>> spec_reader_;
  std::unique_ptr<dds::Reader<msg::AgentStatus>> status_reader_;
  std::unique_ptr<dds::Reader<msg::Observation>> observation_reader_;
  std::unique_ptr<dds::Reader<msg::TrialResult>> result_reader_;
  std::unique_ptr<dds::WaitSet> news_;  // the readers above and the interrupt.
  // (agent id, trial id, attempt) -> the furthest AgentState heard.
  std::map<std::tuple<std::string, std::string, std::uint32_t>, int> reached_;
  // Samples accepted so far: refuses duplicates and statuses out of order.
  wire::SampleLedger ledger_;
  // The other agents' participants this participant hears (its statuses'
  // `heard`), and whether they changed since the last status published.
  HeardAgents heard_;
  bool heard_changed_ = false;
  // Rejoins of the domain so far (see StalledAgents).
  int rejoins_ = 0;
  // COGRASP_TEST_STALL=<this agent's id>: until its first rejoin the agent
  // takes its handshake with the first other agent it hears as stalled: it
  // drops that participant's samples, and reports the stall
  // dds::kHandshakeStall after the first (TestStallDrops, StalledAgents).
  struct TestStall {
    bool armed = false;
    std::optional<dds::ParticipantKey> peer;
    std::string name;  // "cograsp-agent-ID" of the peer
    std::chrono::steady_clock::time_point since;
  };
  TestStall test_stall_;
  // The trial served last (from the start of its Serve until the next one):
  // observations are admitted for it only, so a late one is still named a
  // duplicate rather than a sample of an unknown trial.
  std::optional<wire::TrialContext> trial_context_;
  // Its admitted observations, not yet added to the planner (cleared when the
  // next trial is served).
  std::vector<dds::Sample<msg::Observation>> inbox_;
  std::map<std::string, std::uint32_t> finished_;         // trial id -> attempt with a result.
  std::optional<msg::TrialSpec> pending_spec_;            // a spec that arrived mid-trial.
  std::map<std::string, std::uint32_t> served_;           // trial id -> attempt served.
  int trials_served_ = 0;
};

}  // namespace cograsp
