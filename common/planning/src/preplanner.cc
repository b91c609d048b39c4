#include "cograsp/planning/preplanner.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <mutex>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

#include "cograsp/model/grasp.h"
#include "cograsp/planning/preplan_cache.h"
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

Eigen::Isometry3d PlacementPose(const PreplannerSpec& spec, const Eigen::Vector3d& c) {
  const Eigen::Vector3d offset(spec.placement_offset[0], spec.placement_offset[1],
                               spec.placement_offset[2]);
  Eigen::Isometry3d X_SO = Eigen::Isometry3d::Identity();
  X_SO.translate(c + offset);
  X_SO.rotate(Eigen::AngleAxisd(spec.placement_yaw, Eigen::Vector3d::UnitY()));
  X_SO.translate(-c);
  return X_SO;
}

ApproachSampler::ApproachSampler(const Hand& hand, const Object& object,
                                 const PreplannerSpec& spec)
    : hand_(hand),
      X_OS_(PlacementPose(spec, object.center()).inverse()),
      standoff_(hand.reach() + kStartMargin),
      aperture_(OpenAperture(hand)),
      preshape_(DefaultGraspPreshape(hand)) {}

void ApproachSampler::Add(const Eigen::Vector3d& target_O, const Eigen::Vector3d& approach_O,
                          const Eigen::Vector3d& thumb_O, double extent) {
  if (extent > aperture_) return;  // the hand cannot enclose the object that way.
  // The pattern's pose X_SP, then in the object frame.
  Eigen::Isometry3d X_SP = Eigen::Isometry3d::Identity();
  X_SP.linear() = PalmOrientation(hand_, approach_O, thumb_O);
  X_SP.translation() = target_O - standoff_ * approach_O.normalized();
  ApproachCandidate c;
  c.X_OP_start = X_OS_ * X_SP;
  c.preshape = preshape_;
  candidates_.push_back(c);
}

int Scaled(int n, double density) {
  return std::max(1, static_cast<int>(std::lround(density * n)));
}

std::string SamplingSignature(const PreplannerSpec& spec) {
  std::ostringstream out;
  out.precision(17);
  out << "/density=" << spec.density << "/standoffs=";
  for (std::size_t k = 0; k < spec.standoffs.size(); ++k) {
    out << (k ? "," : "") << spec.standoffs[k];
  }
  if (spec.jitter) out << "/jitter";
  if (spec.placement_yaw != 0.0 || spec.placement_offset != std::array<double, 3>{0.0, 0.0, 0.0}) {
    out << "/placement=" << spec.placement_yaw << "," << spec.placement_offset[0] << ","
        << spec.placement_offset[1] << "," << spec.placement_offset[2];
  }
  return out.str();
}

std::unique_ptr<PrePlanner> MakePrePlanner(const PreplannerSpec& spec) {
  if (spec.kind == "primitive") return MakePrimitivePlanner(spec);
  if (spec.kind == "trajectory") return MakeTrajectoryPlanner(spec);
  throw std::invalid_argument("unknown pre-planner '" + spec.kind + "'");
}

ClosedGrasps CloseCandidates(const PrePlanner& planner, const Hand& hand, const Object& object,
                             std::uint64_t seed, WorkerPool* pool, const ProgressFn& progress) {
  std::mt19937_64 rng(seed);
  const std::vector<ApproachCandidate> candidates = planner.Propose(object, hand, &rng);
  const std::vector<double>& standoffs = planner.standoffs();
  const int n = static_cast<int>(candidates.size());
  std::vector<std::vector<GraspResult>> results(static_cast<std::size_t>(n));
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  auto close = [&](int k) {
    const ApproachCandidate& c = candidates[static_cast<std::size_t>(k)];
    GraspOptions options;
    options.preshape = c.preshape;
    results[static_cast<std::size_t>(k)] =
        ApproachAndGraspAtStandoffs(hand, object, c.X_OP_start, standoffs, options);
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
  // Distinct grasps only: two stand-offs (or two approaches) that close to the same
  // pose and joints are one candidate.
  std::set<std::vector<double>> seen;
  for (const std::vector<GraspResult>& grasps : results) {
    for (const GraspResult& g : grasps) {
      ++closed.closes;
      if (g.status != GraspStatus::kOk || g.contacts.empty()) continue;
      const PoseVector pose = ToPoseVector(g.state.X_OP);
      std::vector<double> key(pose.data(), pose.data() + pose.size());
      key.insert(key.end(), g.state.joints.data(), g.state.joints.data() + g.state.joints.size());
      if (!seen.insert(std::move(key)).second) continue;
      closed.poses.push_back(pose);
      closed.joints.push_back(g.state.joints);
    }
  }
  const GraspMetric nts;
  const int m = static_cast<int>(closed.poses.size());
  closed.epsilon_bound.assign(static_cast<std::size_t>(m), 0.0);
  auto bound = [&](int k) {
    const std::size_t i = static_cast<std::size_t>(k);
    HandState state{FromPoseVector(closed.poses[i]), closed.joints[i]};
    std::vector<Contact> contacts;
    for (const HandContact& c : FindContacts(hand, object, state)) contacts.push_back(c.contact);
    const double mu = object.friction().value_or(hand.friction());
    for (Contact& c : contacts) c.friction = mu;
    if (contacts.empty()) return;
    closed.epsilon_bound[i] = nts.UpperBound(nts.Support(PrimitiveWrenches(contacts, object.frame())));
  };
  if (pool) {
    pool->ParallelFor(m, bound);
  } else {
    for (int k = 0; k < m; ++k) bound(k);
  }
  return closed;
}

HypothesisSelection SelectHypotheses(const ClosedGrasps& closed, const Hand& hand,
                                     const Object& object, int keep, WorkerPool* pool) {
  const int n = static_cast<int>(closed.poses.size());
  keep = std::min(std::max(keep, 0), n);
  const GraspMetric nts;
  // -1: not evaluated yet. Evaluate sets both keys (the signed one is -d+ when
  // epsilon is 0).
  std::vector<double> epsilon(static_cast<std::size_t>(n), -1.0);
  std::vector<double> signed_eps(static_cast<std::size_t>(n), -std::numeric_limits<double>::max());
  auto evaluate = [&](const std::vector<int>& which) {
    auto one = [&](int k) {
      const std::size_t i = static_cast<std::size_t>(which[static_cast<std::size_t>(k)]);
      if (epsilon[i] >= 0.0) return;
      const Hypothesis h =
          RebuildHypothesis(hand, object, closed.poses[i], closed.joints[i], nts, false);
      epsilon[i] = h.contacts.empty() ? 0.0 : h.single.rho;
      signed_eps[i] = h.single.signed_quality;
    };
    if (pool) {
      pool->ParallelFor(static_cast<int>(which.size()), one);
    } else {
      for (int k = 0; k < static_cast<int>(which.size()); ++k) one(k);
    }
  };
  // Evaluate in decreasing bound order, a batch at a time, until the keep-th best
  // epsilon found is above every bound not yet evaluated (ties need evaluating too).
  std::vector<int> by_bound(static_cast<std::size_t>(n));
  std::iota(by_bound.begin(), by_bound.end(), 0);
  std::stable_sort(by_bound.begin(), by_bound.end(), [&](int a, int b) {
    return closed.epsilon_bound[static_cast<std::size_t>(a)] >
           closed.epsilon_bound[static_cast<std::size_t>(b)];
  });
  std::vector<double> found;
  std::size_t next = 0;
  bool enough = false;
  while (next < by_bound.size() && !enough) {
    if (closed.epsilon_bound[static_cast<std::size_t>(by_bound[next])] <= 0.0) break;
    const std::size_t end = std::min(by_bound.size(), next + std::max<std::size_t>(keep, 16));
    evaluate(std::vector<int>(by_bound.begin() + static_cast<long>(next),
                              by_bound.begin() + static_cast<long>(end)));
    for (std::size_t k = next; k < end; ++k) {
      const double e = epsilon[static_cast<std::size_t>(by_bound[k])];
      if (e > 0.0) found.push_back(e);
    }
    next = end;
    if (static_cast<int>(found.size()) >= keep && keep > 0) {
      std::nth_element(found.begin(), found.begin() + (keep - 1), found.end(), std::greater<>());
      const double kth = found[static_cast<std::size_t>(keep - 1)];
      enough = next >= by_bound.size() ||
               closed.epsilon_bound[static_cast<std::size_t>(by_bound[next])] < kth;
    }
  }
  std::vector<int> order;
  if (enough || keep == 0) {
    for (std::size_t k = 0; k < next; ++k) {
      if (epsilon[static_cast<std::size_t>(by_bound[k])] > 0.0) order.push_back(by_bound[k]);
    }
  } else {
    // Fewer than keep force-closure grasps: every grasp takes part, non-closure
    // ones ranked by their signed epsilon.
    order = by_bound;
    evaluate(order);
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const std::size_t i = static_cast<std::size_t>(a), j = static_cast<std::size_t>(b);
    if (epsilon[i] != epsilon[j]) return epsilon[i] > epsilon[j];
    if (signed_eps[i] != signed_eps[j]) return signed_eps[i] > signed_eps[j];
    return a < b;
  });
  if (static_cast<int>(order.size()) > keep) order.resize(static_cast<std::size_t>(keep));
  HypothesisSelection out;
  for (int k : order) out.emplace_back(k, epsilon[static_cast<std::size_t>(k)]);
  return out;
}

HypothesisSet ScoreAndKeep(const ClosedGrasps& closed, const HypothesisSelection& chosen,
                           const Hand& hand, const Object& object, const GraspMetric& metric,
                           WorkerPool* pool) {
  HypothesisSet set;
  set.hand = &hand;
  set.candidates = closed.candidates;
  set.closed = static_cast<int>(closed.poses.size());
  set.items.resize(chosen.size());
  auto score = [&](int k) {
    const std::size_t i = static_cast<std::size_t>(chosen[static_cast<std::size_t>(k)].first);
    Hypothesis h = RebuildHypothesis(hand, object, closed.poses[i], closed.joints[i], metric, false);
    h.epsilon = chosen[static_cast<std::size_t>(k)].second;
    set.items[static_cast<std::size_t>(k)] = std::move(h);
  };
  if (pool) {
    pool->ParallelFor(static_cast<int>(chosen.size()), score);
  } else {
    for (int k = 0; k < static_cast<int>(chosen.size()); ++k) score(k);
  }
  for (const Hypothesis& h : set.items) set.force_closure += h.epsilon > 0.0 ? 1 : 0;
  ComputeEnvelope(&set);
  return set;
}

HypothesisSet GenerateHypotheses(const PrePlanner& planner, const Hand& hand,
                                 const Object& object, const GraspMetric& metric, int keep,
                                 std::uint64_t seed, WorkerPool* pool,
                                 const ProgressFn& progress, PreplanCache* cache) {
  auto close = [&] { return CloseCandidates(planner, hand, object, seed, pool, progress); };
  if (!cache) {
    const ClosedGrasps closed = close();
    return ScoreAndKeep(closed, SelectHypotheses(closed, hand, object, keep, pool), hand, object,
                        metric, pool);
  }
  std::string key = object.checksum() + "/" + hand.checksum() + "/" + planner.signature();
  if (planner.uses_seed()) key += "/seed=" + std::to_string(seed);
  const std::shared_ptr<const ClosedGrasps> closed = cache->Get(key, close);
  const HypothesisSelection chosen = cache->Selection(
      key, keep, [&] { return SelectHypotheses(*closed, hand, object, keep, pool); });
  return ScoreAndKeep(*closed, chosen, hand, object, metric, pool);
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
