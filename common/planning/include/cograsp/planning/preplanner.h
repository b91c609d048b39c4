#pragma once
/// @file Pre-planners (DESIGN §5.3): samplers of approach poses, and the loop
/// that closes the hand at each, scores it and keeps the best N hypotheses.

#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cograsp/model/hand.h"
#include "cograsp/model/object.h"
#include "cograsp/planning/hypothesis.h"
#include "cograsp/planning/metric.h"
#include "cograsp/planning/trial.h"
#include "cograsp/planning/worker_pool.h"

namespace cograsp {

/// A start pose for an approach: the palm frame in the object frame, with the
/// palm's approach axis pointing at the object, and the preshape to open to.
struct ApproachCandidate {
  Eigen::Isometry3d X_OP_start = Eigen::Isometry3d::Identity();  ///< palm start pose.
  std::string preshape;                                          ///< "" = open.
};

/// A sampler of approach poses (OMPL style: a new sampler is one new subclass).
class PrePlanner {
 public:
  virtual ~PrePlanner() = default;
  /// "primitive" or "trajectory".
  virtual std::string name() const = 0;
  /// Approach candidates for @p hand on @p object; random draws only from @p rng.
  virtual std::vector<ApproachCandidate> Propose(const Object& object, const Hand& hand,
                                                 std::mt19937_64* rng) const = 0;
  /// A string that identifies the sampler and every parameter it uses (and
  /// whether its proposals depend on the seed): pre-planning caches key on it.
  virtual std::string signature() const = 0;
  /// True when Propose draws from the generator.
  virtual bool uses_seed() const = 0;
  /// The stand-offs (m) every approach backs off by before closing (0 = in contact).
  virtual const std::vector<double>& standoffs() const = 0;
};

/// The hand closed at every candidate that touched the object, before any trial
/// metric: what pre-planning costs, shared by every metric. Grasps are in
/// (approach, stand-off) order and distinct (no two share pose and joints); each
/// has the exact upper bound max(0, min_u h_W(u)) on its epsilon (DESIGN §9).
struct ClosedGrasps {
  int candidates = 0;                  ///< approaches tried.
  int closes = 0;                      ///< approaches x stand-offs closed.
  std::vector<PoseVector> poses;       ///< canonical palm poses after closing.
  std::vector<Eigen::VectorXd> joints; ///< joint values after closing.
  std::vector<double> epsilon_bound;   ///< upper bound on each grasp's epsilon.
};

/// The first @p keep grasps of @p closed in the order an agent keeps hypotheses
/// (issue 11 item 2). The order is the same for every metric a trial may plan
/// with, so GO_T, GO_eps, TS and NTS of one case are computed over the same pairs:
/// single-hand epsilon descending, then signed epsilon descending (for non-closure
/// grasps -d+ to the unit L1 ball: closer to closure first), then (approach,
/// stand-off) order. Exact; epsilon is computed only where the bounds cannot rule a
/// grasp out. Returns (index into @p closed, epsilon) pairs, best first.
using HypothesisSelection = std::vector<std::pair<int, double>>;
HypothesisSelection SelectHypotheses(const ClosedGrasps& closed, const Hand& hand,
                                     const Object& object, int keep, WorkerPool* pool);

class PreplanCache;  // preplan_cache.h

/// The object's pose X_SO in the frame S the samplers lay their pattern out in
/// (the object's nominal pose): yaw spec.placement_yaw about +Y through the centroid
/// @p c, then spec.placement_offset. Identity for the nominal placement. Samplers
/// move their candidates into the object frame by X_SO^-1.
Eigen::Isometry3d PlacementPose(const PreplannerSpec& spec, const Eigen::Vector3d& c);

/// The sampler a trial names. @throws std::invalid_argument for an unknown kind.
std::unique_ptr<PrePlanner> MakePrePlanner(const PreplannerSpec& spec);

/// The palm orientation whose approach axis points along @p approach_O and whose
/// thumb axis points along @p thumb_O (made perpendicular to the approach).
Eigen::Matrix3d PalmOrientation(const Hand& hand, const Eigen::Vector3d& approach_O,
                                const Eigen::Vector3d& thumb_O);

/// The preshape grasps start from: "two_opposite_one" where the hand has it
/// (the primitive planner's preshape, DESIGN §5.3), else open ("").
std::string DefaultGraspPreshape(const Hand& hand);

/// The widest the open hand reaches across its approach axis, doubled: objects
/// wider than this along the closing direction cannot be enclosed.
double OpenAperture(const Hand& hand);

/// Progress of a long loop: (done, total).
using ProgressFn = std::function<void(int, int)>;

/// Approaches @p hand to contact at every candidate and closes it at every
/// stand-off (in parallel); keeps the distinct closed grasps with their bounds.
ClosedGrasps CloseCandidates(const PrePlanner& planner, const Hand& hand, const Object& object,
                             std::uint64_t seed, WorkerPool* pool,
                             const ProgressFn& progress = {});

/// Keeps the grasps @p chosen by SelectHypotheses (whatever @p metric) and scores
/// them with @p metric (contacts rebuilt at each canonical pose). The set's items
/// are in that order; force_closure counts those with epsilon > 0.
HypothesisSet ScoreAndKeep(const ClosedGrasps& closed, const HypothesisSelection& chosen,
                           const Hand& hand, const Object& object, const GraspMetric& metric,
                           WorkerPool* pool);

/// CloseCandidates and SelectHypotheses (each through @p cache when given), then
/// ScoreAndKeep. Deterministic: a cached step returns what computing it returns.
HypothesisSet GenerateHypotheses(const PrePlanner& planner, const Hand& hand,
                                 const Object& object, const GraspMetric& metric, int keep,
                                 std::uint64_t seed, WorkerPool* pool,
                                 const ProgressFn& progress = {}, PreplanCache* cache = nullptr);

/// Re-creates a grasp seen at @p X_OP_seen with @p hand: closes it there, and if
/// that pose starts in collision, backs off along the approach axis and approaches.
/// Returns a hypothesis with no contacts when nothing could be closed.
Hypothesis GraspAtObservedPose(const Hand& hand, const Object& object,
                               const Eigen::Isometry3d& X_OP_seen, const GraspMetric& metric);

}  // namespace cograsp
