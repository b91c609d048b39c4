#pragma once
/// @file The replay page of a trial: one self-contained HTML file (three.js viewer
/// bundled at build time, scene data inlined) that shows the object, every agent's
/// hypotheses, executed grasps, observed poses, the GO tuple, the pair-quality
/// heatmap, the timeline of a DDS run and the result table. It fetches nothing and
/// works from file://.
///
/// The page is built in two steps so that every trial pipeline can feed it:
/// an adapter fills a ReplayInput (plain data, pointers not owned), and
/// BuildReplayJson turns it into the scene JSON that WriteReplayHtml inlines.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cograsp/model/hand.h"
#include "cograsp/model/object.h"
#include "cograsp/planning/hypothesis.h"
#include "cograsp/planning/matrices.h"
#include "cograsp/planning/trial.h"

namespace cograsp {

class TrialSession;
struct TrialRecord;

/// What a later agent saw of an earlier agent's executed grasp.
struct ReplayObservation {
  int observed_agent = -1;               ///< turn index of the agent seen.
  PoseVector pose = PoseVector::Zero();  ///< the observed (noisy) palm pose X_OP.
};

/// One agent of the trial, in turn order.
struct ReplayAgent {
  std::string id;                              ///< agent id.
  const Hand* hand = nullptr;                  ///< its true hand (not owned).
  const HypothesisSet* hypotheses = nullptr;   ///< its hypotheses (not owned; null: none yet).
  int choice = -1;                             ///< executed hypothesis (-1: did not execute).
  std::vector<ReplayObservation> observations; ///< what it saw of earlier agents.
};

/// Everything a replay page shows; filled by one adapter per trial pipeline.
struct ReplayInput {
  const Object* object = nullptr;  ///< the object (not owned).
  std::vector<ReplayAgent> agents; ///< in turn order.
  std::vector<int> go;             ///< GO tuple, one index per agent (empty: not computed).
  /// Joint quality of every pair (row: agent 0, column: agent 1); null: no heatmap.
  const QualityMatrix* matrix = nullptr;
  std::string quality_label = "rho";  ///< what rho is ("epsilon" or "rho T3").
  nlohmann::json record = nlohmann::json::object();  ///< result.json (status, reason, extra...).
  /// What a DDS referee measured beyond the record (scene key "timeline", schema in
  /// README.md); null: none.
  nlohmann::json timeline;
};

/// The scene JSON of @p input (schema "cograsp-replay/1", documented in
/// common/replay/README.md). Poses are [x, y, z, qw, qx, qy, qz] in the object frame.
/// @throws std::invalid_argument if the object is missing or a choice / GO index is
/// out of range.
nlohmann::json BuildReplayJson(const ReplayInput& input);

/// Adds to every later agent of @p input the observation of each earlier agent's
/// executed grasp (agents with a choice and hypotheses), redrawn with
/// ObserveExecutedGrasp from @p spec's seed: the pose the agent received, since
/// every (observed, recipient) pair has its own stream, in-process and over DDS.
void AddRedrawnObservations(const TrialSpec& spec, const Object& object, ReplayInput* input);

/// The adapter for a cograsp-plan trial after Run: agents, hands, hypotheses,
/// choices, the observations each later agent received (redrawn from the trial's
/// seed exactly as Run drew them), GO, and @p record. @p matrix is optional.
ReplayInput ReplayInputFromTrial(const TrialSession& trial, const TrialRecord& record,
                                 const QualityMatrix* matrix);

/// Writes the replay page of a cograsp-plan trial after Run to @p path. For two
/// agents the heatmap shows @p qt, or (null) the full matrix of the true hands,
/// evaluated here. @throws std::runtime_error as WriteReplayHtml.
void WriteTrialReplay(TrialSession& trial, const TrialRecord& record, const std::string& path,
                      const QualityMatrix* qt = nullptr);

/// @p text with <, >, & and " as HTML entities (for element text and attribute values).
std::string EscapeHtml(const std::string& text);

/// Whether this build carries the viewer bundle (false when npm was missing).
bool ReplayViewerAvailable();

/// The HTML page of @p scene: the viewer bundle and the scene inlined.
/// @throws std::runtime_error when the build has no viewer bundle.
std::string ReplayHtml(const nlohmann::json& scene);

/// Writes ReplayHtml(@p scene) to @p path (atomically, via a temporary file).
/// @throws std::runtime_error naming the file, or when the build has no bundle.
void WriteReplayHtml(const std::string& path, const nlohmann::json& scene);

}  // namespace cograsp
