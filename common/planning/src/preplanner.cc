#include "cograsp/planning/preplanner.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <numeric>
#include <stdexcept>

#include "cograsp/model/grasp.h"
#include "preplanners.h"

namespace cograsp {
namespace {

// Extra distance beyond the hand's reach at which approaches start.
constexpr double kStartMargin = 0.01;

// How far back from an observed pose that starts in collision the hand retreats.
constexpr double kObservedBackOff = 0.05;

// A closed hand as a hypothesis at its canonical pose (no contacts when the
// grasp failed), exactly as a receiver of its pose and joints rebuilds it.
Hypothesis ToHypothesis(const Hand& hand, const Object& object, const GraspResult& g,
                        const GraspMetric& metric) {
  if (g.status != GraspStatus::kOk) {
    return MakeHypothesis(hand, object, g.state, {}, {}, metric);
  }
  return RebuildHypothesis(hand, object, ToPoseVector(g.state.X_OP), g.state.joints, metric);
}

}  // namespace

Eigen::Matrix3d PalmOrientation(const Hand& hand, const Eigen::Vector3d& approach_O,
                                const Eigen::Vector3d& thumb_O) {
  // Frames: columns (approach, thumb, approach x thumb) in palm (P) and object (O).
  const Eigen::Vector3d z_O = approach_O.normalized();
  const Eigen::Vector3d y_O = (thumb_O - thumb_O.dot(z_O) * z_O).normalized();
  Eigen::Matrix3d F_O, F_P;
  F_O << z_O, y_O, z_O.cross(y_O);
  const Eigen::Vector3d z_P = hand.approach_axis();
  const Eigen::Vector3d y_P = (hand.thumb_axis() - hand.thumb_axis().dot(z_P) * z_P).normalized();
  F_P << z_P, y_P, z_P.cross(y_P);
  return F_O * F_P.transpose();  // R_OP maps palm axes onto object directions.
}

double OpenAperture(const Hand& hand) {
  const HandState open = hand.MakeState(Eigen::Isometry3d::Identity(), DefaultGraspPreshape(hand));
  const std::vector<Eigen::Isometry3d> X_PL = hand.LinkPoses(open);
  const Eigen::Vector3d z = hand.approach_axis();
  double widest = 0.0;
  for (std::size_t l = 0; l < hand.links().size(); ++l) {
    for (const Eigen::Vector3d& p_L : hand.links()[l].samples_L) {
      const Eigen::Vector3d p = X_PL[l] * p_L;
      widest = std::max(widest, (p - p.dot(z) * z).norm());
    }
  }
  return 2.0 * widest;
}

std::string DefaultGraspPreshape(const Hand& hand) {
  return hand.preshapes().count("two_opposite_one") ? "two_opposite_one" : "";
}

ApproachSampler::ApproachSampler(const Hand& hand, const Object&)
    : hand_(hand),
      standoff_(hand.reach() + kStartMargin),
      aperture_(OpenAperture(hand)),
      preshape_(DefaultGraspPreshape(hand)) {}

void ApproachSampler::Add(const Eigen::Vector3d& target_O, const Eigen::Vector3d& approach_O,
                          const Eigen::Vector3d& thumb_O, double extent) {
  if (extent > aperture_) return;  // the hand cannot enclose the object that way.
  ApproachCandidate c;
  c.X_OP_start.linear() = PalmOrientation(hand_, approach_O, thumb_O);
  c.X_OP_start.translation() = target_O - standoff_ * approach_O.normalized();
  c.preshape = preshape_;
  candidates_.push_back(c);
}

std::unique_ptr<PrePlanner> MakePrePlanner(const PreplannerSpec& spec) {
  if (spec.kind == "primitive") return MakePrimitivePlanner();
  if (spec.kind == "trajectory") return MakeTrajectoryPlanner(spec);
  throw std::invalid_argument("unknown pre-planner '" + spec.kind + "'");
}

std::shared_ptr<const ClosedGrasps> PreplanCache::Get(
    const std::string& key, const std::function<ClosedGrasps()>& compute) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = entries_.find(key);
    if (it != entries_.end()) return it->second;
  }
  auto value = std::make_shared<const ClosedGrasps>(compute());
  std::lock_guard<std::mutex> lock(mutex_);
  return entries_.emplace(key, std::move(value)).first->second;
}

std::size_t PreplanCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return entries_.size();
}

ClosedGrasps CloseCandidates(const PrePlanner& planner, const Hand& hand, const Object& object,
                             std::uint64_t seed, WorkerPool* pool, const ProgressFn& progress) {
  std::mt19937_64 rng(seed);
  const std::vector<ApproachCandidate> candidates = planner.Propose(object, hand, &rng);
  const int n = static_cast<int>(candidates.size());
  std::vector<GraspResult> results(static_cast<std::size_t>(n));
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  auto close = [&](int k) {
    const ApproachCandidate& c = candidates[static_cast<std::size_t>(k)];
    GraspOptions options;
    options.preshape = c.preshape;
    results[static_cast<std::size_t>(k)] = ApproachAndGrasp(hand, object, c.X_OP_start, options);
    const int d = ++done;
    if (progress && (d % 64 == 0 || d == n)) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      progress(d, n);
    }
  };
  if (pool) {
    pool->ParallelFor(n, close);
  } else {
    for (int k = 0; k < n; ++k) close(k);
  }
  ClosedGrasps closed;
  closed.candidates = n;
  for (const GraspResult& g : results) {
    if (g.status != GraspStatus::kOk || g.contacts.empty()) continue;
    closed.poses.push_back(ToPoseVector(g.state.X_OP));
    closed.joints.push_back(g.state.joints);
  }
  return closed;
}

HypothesisSet ScoreAndKeep(const ClosedGrasps& closed, const Hand& hand, const Object& object,
                           const GraspMetric& metric, int keep, WorkerPool* pool) {
  const int n = static_cast<int>(closed.poses.size());
  std::vector<Hypothesis> grasps(static_cast<std::size_t>(n));
  auto score = [&](int k) {
    const std::size_t i = static_cast<std::size_t>(k);
    grasps[i] = RebuildHypothesis(hand, object, closed.poses[i], closed.joints[i], metric, false);
  };
  if (pool) {
    pool->ParallelFor(n, score);
  } else {
    for (int k = 0; k < n; ++k) score(k);
  }
  std::vector<int> order;
  for (int k = 0; k < n; ++k) {
    if (!grasps[static_cast<std::size_t>(k)].contacts.empty()) order.push_back(k);
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return RanksAbove(grasps[static_cast<std::size_t>(a)].single,
                      grasps[static_cast<std::size_t>(b)].single);
  });
  HypothesisSet set;
  set.hand = &hand;
  set.candidates = closed.candidates;
  set.closed = static_cast<int>(order.size());
  for (int k : order) {
    if (static_cast<int>(set.items.size()) >= keep) break;
    set.items.push_back(std::move(grasps[static_cast<std::size_t>(k)]));
  }
  auto fill = [&](int k) { FillEpsilon(&set.items[static_cast<std::size_t>(k)], metric); };
  if (pool) {
    pool->ParallelFor(static_cast<int>(set.items.size()), fill);
  } else {
    for (int k = 0; k < static_cast<int>(set.items.size()); ++k) fill(k);
  }
  ComputeEnvelope(&set);
  return set;
}

HypothesisSet GenerateHypotheses(const PrePlanner& planner, const Hand& hand,
                                 const Object& object, const GraspMetric& metric, int keep,
                                 std::uint64_t seed, WorkerPool* pool,
                                 const ProgressFn& progress, PreplanCache* cache) {
  auto compute = [&] { return CloseCandidates(planner, hand, object, seed, pool, progress); };
  if (!cache) return ScoreAndKeep(compute(), hand, object, metric, keep, pool);
  std::string key = object.checksum() + "/" + hand.checksum() + "/" + planner.signature();
  if (planner.uses_seed()) key += "/seed=" + std::to_string(seed);
  return ScoreAndKeep(*cache->Get(key, compute), hand, object, metric, keep, pool);
}

Hypothesis GraspAtObservedPose(const Hand& hand, const Object& object,
                               const Eigen::Isometry3d& X_OP_seen, const GraspMetric& metric) {
  GraspOptions options;
  options.preshape = DefaultGraspPreshape(hand);
  GraspResult g = AutoGrasp(hand, object, X_OP_seen, options);
  if (g.status == GraspStatus::kStartInCollision) {
    Eigen::Isometry3d X_OP_back = X_OP_seen;
    X_OP_back.translation() -= kObservedBackOff * (X_OP_seen.rotation() * hand.approach_axis());
    g = ApproachAndGrasp(hand, object, X_OP_back, options);
  }
  return ToHypothesis(hand, object, g, metric);
}

}  // namespace cograsp
