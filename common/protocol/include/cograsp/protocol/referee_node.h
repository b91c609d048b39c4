#pragma once
/// @file The referee process's protocol (DESIGN §8): announces trials, listens
/// to every agent with complete information, computes GO and scores each trial.
/// It never relays between agents: if it vanishes, the agents finish alone.

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "cograsp/dds/participant.h"
#include "cograsp/dds/qos.h"
#include "cograsp/dds/reader.h"
#include "cograsp/dds/shutdown.h"
#include "cograsp/dds/waitset.h"
#include "cograsp/dds/writer.h"
#include "cograsp/model/hand.h"
#include "cograsp/model/object.h"
#include "cograsp/planning/result.h"
#include "cograsp/planning/trial.h"
#include "cograsp/planning/trial_cache.h"
#include "cograsp/planning/worker_pool.h"
#include "cograsp/protocol/convert.h"
#include "cograsp/protocol/wire_check.h"

namespace cograsp {

/// How a referee process is configured (its command line).
struct RefereeOptions {
  std::vector<std::string> trial_paths;  ///< trial files, run in order.
  std::string results_dir;               ///< DIR/<trial id>/result.json, DIR/results.jsonl.
  int domain = 0;                        ///< DDS domain id.
  dds::Transport transport = dds::Transport::kDefault;         ///< default | udp.
  std::chrono::milliseconds lease = dds::kDefaultStatusLease;  ///< agents' liveliness lease.
  int threads = 0;  ///< worker threads for GO (0: all cores).
};

/// Exit codes of cograsp-referee.
enum RefereeExit : int {
  kRefereeOk = 0,        ///< every trial ok.
  kRefereeBadInput = 2,  ///< a trial, object or hand file is bad.
  kRefereeAborted = 3,   ///< at least one trial ended aborted.
  kRefereeSignal = 130,  ///< stopped by SIGINT/SIGTERM (results so far are written).
};

/// A trial file as the referee holds it: its spec, and its object and hands,
/// loaded once.
struct LoadedTrial {
  TrialSpec spec;                        ///< parsed and validated.
  std::shared_ptr<const Object> object;  ///< the trial's object (shared by trials naming it).
  std::vector<Hand> hands;               ///< every agent's true hand, in turn order.
};

/// Reads and validates every trial file (object and hands load too, each file
/// once). @throws TrialError naming the file and key.
std::vector<LoadedTrial> LoadTrials(const std::vector<std::string>& paths);

/// Trial ids done in a results.jsonl: those with an ok record (ResultsJournal).
std::set<std::string> RecordedTrials(const std::string& results_jsonl);

/// A short table of trials (one line each) for the user.
void PrintSummary(const std::vector<TrialRecord>& records, std::ostream& out);

/// One referee process. Owns its DDS entities (RAII).
class RefereeNode {
 public:
  /// Joins the domain.
  RefereeNode(RefereeOptions options, dds::ShutdownSignal* shutdown);
  ~RefereeNode();

  /// Runs every trial not yet in results.jsonl; returns the exit code.
  int Run(const std::vector<LoadedTrial>& trials);

 private:
  struct Live;  // the state of the trial being run.

  void Log(const std::string& line) const;
  bool Stopping() const;
  void JoinDomain();
  void LeaveDomain();
  bool ForcedRejoinDue() const;
  bool MayRejoin() const;
  std::vector<std::string> StalledAgents() const;
  void Rejoin(const std::vector<std::string>& stalled);
  TrialRecord RunTrial(const LoadedTrial& trial);
  std::string NotYetTeam(const Live& live) const;
  bool Announce(Live* live, TrialRecord* record);
  bool FollowTrial(Live* live);
  bool Await(Live* live, const std::function<bool()>& done,
             std::chrono::steady_clock::time_point deadline,
             const std::function<std::string()>& timeout_reason);
  void RebuildArrived(Live* live);
  bool Watch(Live* live);
  void NoteStatus(Live* live, const dds::WriterHandle& writer, const msg::AgentStatus& s);
  void NoteLoss(Live* live, const dds::WriterLost<msg::AgentStatus>& lost);
  bool Forget(const std::string& id, const dds::WriterHandle& writer);
  void Record(TrialRecord* record, ResultsJournal* journal, std::uint32_t attempt);

  RefereeOptions options_;
  dds::ShutdownSignal* shutdown_;
  TrialCache cache_;  // metrics and GO, shared by the trials of this run.
  WorkerPool pool_;   // rebuilds of hypotheses and GO.
  std::unique_ptr<dds::Participant> participant_;
  dds::ShutdownSignal::Registration interrupt_on_signal_;
  std::unique_ptr<dds::Writer<msg::TrialSpec>> spec_writer_;
  std::unique_ptr<dds::Writer<msg::TrialResult>> result_writer_;
  std::unique_ptr<dds::Reader<msg::AgentStatus>> status_reader_;
  std::unique_ptr<dds::Reader<msg::Hypotheses>> hypotheses_reader_;
  std::unique_ptr<dds::Reader<msg::ExecutedGrasp>> executed_reader_;
  std::unique_ptr<dds::WaitSet> news_;  // the readers above and the interrupt.
  // Agents heard and neither lost nor shut down since, across trials: agent id
  // -> its status writers (one, unless two processes claim the id) -> latest
  // status. A trial's discovery phase starts from them: an idle agent
  // publishes nothing new until a trial is announced.
  std::map<std::string, std::map<dds::WriterHandle, msg::AgentStatus>> present_;
  // Samples accepted so far: refuses duplicates and statuses out of order.
  wire::SampleLedger ledger_;
  std::unique_ptr<Live> last_;  // the last trial run, until its replay page is written.
  // Rejoins of the domain so far (see StalledAgents), and whether a trial was
  // announced: only before the first announcement may the referee rejoin.
  int rejoins_ = 0;
  bool announced_ = false;
  bool test_rejoin_ = false;  // COGRASP_TEST_REJOIN (see ForcedRejoinDue)
};

}  // namespace cograsp
