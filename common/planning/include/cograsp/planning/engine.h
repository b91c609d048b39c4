#pragma once
/// @file The pair (tuple) engine: JointQualityOracle implementations over
/// hypothesis sets, with cached, parallel, exactly bounded evaluation (DESIGN §4.5, §9).

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "cograsp/planning/hypothesis.h"
#include "cograsp/planning/joint_quality.h"
#include "cograsp/planning/metric.h"
#include "cograsp/planning/worker_pool.h"

namespace cograsp {

/// Shared machinery of the oracles: a cache of joint qualities keyed by tuple,
/// batch evaluation on a worker pool, and counters.
class CachedOracle : public JointQualityOracle {
 public:
  /// @p pool may be null (serial); not owned.
  CachedOracle(const GraspMetric& metric, WorkerPool* pool);

  JointQuality Evaluate(const Tuple& tuple) const final;
  /// Each tuple not in the cache is computed in the order of its Key (so that
  /// tuples with one key get one value, whichever comes first).
  std::vector<JointQuality> EvaluateBatch(const std::vector<Tuple>& tuples) const final;
  /// GraspMetric::RefinedUpperBound of each tuple's united wrenches (context
  /// included), in parallel on the pool. Its hints are the directions that bounded
  /// below the target in the latest calls (the last kBoundHints of them), so that
  /// tuples that share hypotheses with earlier ones seldom need the descent.
  std::vector<double> TighterUpperBounds(const std::vector<Tuple>& tuples,
                                         double target) const final;

  /// The table bound of each tuple's united support tables, lowered to
  /// GraspMetric::VertexUpperBound of its united wrenches (context included), in
  /// parallel on the pool. Each key's bound is computed once and kept (tuples with one
  /// key get one bound); a key already evaluated exactly gets its value. The load
  /// vertices' optimal bases are kept per key: a key's LP for load vertex k starts from
  /// the basis of the same vertex of a key with one entry less bounded before this call
  /// (the one with the least gauge), which stays primal feasible with the added columns;
  /// the one-entry keys' LPs (one hypothesis, with the context) are solved for that on
  /// first need. Where the start comes from changes a bound only by LP round-off, and it
  /// depends on the calls before, never on the batch or the thread count.
  std::vector<double> VertexUpperBounds(const std::vector<Tuple>& tuples) const final;

  /// Distinct joint grasps evaluated exactly so far.
  long evaluated() const { return evaluated_.load(); }
  /// Distinct joint grasps bounded by VertexUpperBounds' LP so far.
  long vertex_bounded() const { return vertex_bounded_.load(); }

 protected:
  /// The canonical cache key of @p tuple (e.g. sorted when slots are interchangeable).
  virtual Tuple Key(const Tuple& tuple) const { return tuple; }
  /// The entries (hand, hypothesis) of the joint grasp, context included.
  virtual void Entries(const Tuple& tuple, std::vector<const Hand*>* hands,
                       std::vector<const Hypothesis*>* grasps) const = 0;
  /// How many of Entries()'s first entries are a fixed context (observed grasps)
  /// rather than choices of the tuple.
  virtual std::size_t ContextEntries() const { return 0; }
  /// Joint quality of explicit entries: infeasible if any two hands collide,
  /// except two context entries (both grasps were executed: an overlap between
  /// them is observation noise, and no choice can change it); else the metric
  /// of the union of their wrenches.
  JointQuality Compute(const Tuple& tuple) const;
  /// Compute's answer for the tuple's entries @p a and @p b (after the context) from an
  /// oracle's cache of the same test (false: one hypothesis or their hands collide), or
  /// nullopt: Compute runs HypothesesCollide on the entries it already has.
  virtual std::optional<bool> CachedCompatible(const Tuple& /*tuple*/, std::size_t /*a*/,
                                               std::size_t /*b*/) const {
    return std::nullopt;
  }
  /// The bound of the metric for the union of @p grasps' support tables.
  double BoundOf(const std::vector<const Hypothesis*>& grasps,
                 const SupportTable* extra = nullptr) const;

  const GraspMetric& metric_;
  WorkerPool* pool() const { return pool_; }
  /// body(m) for m in [0, n): on the pool when there is one and n > 1, else in order.
  void ForEach(std::size_t n, const std::function<void(int)>& body) const;

 private:
  WorkerPool* pool_;
  mutable std::mutex mutex_;
  mutable std::map<Tuple, JointQuality> cache_;
  static constexpr std::size_t kBoundHints = 8;
  mutable std::vector<BoundDirection> hints_;      // guarded by mutex_.
  mutable std::map<Tuple, double> vertex_bounds_;  // guarded by mutex_.
  // A load vertex's optimum for a key, its basis as (hypothesis, column of its wrenches).
  struct KeptGauge {
    bool optimal = false;
    double gauge = 0.0;
    std::array<std::pair<const Hypothesis*, int>, 6> columns{};
    Eigen::Matrix<double, 6, 6> inverse;  // of the basis's columns
  };
  // The keys with one entry less whose load-vertex optima can start @p key's LPs.
  std::vector<Tuple> SubKeys(const Tuple& key) const;
  // The table bound lowered to the vertex bound of @p key, each load vertex's LP started
  // from the nearest optimum of @p known (sub-keys'); the optima go to @p keep.
  double BoundWithStarts(const Tuple& key, const std::vector<const std::vector<KeptGauge>*>& known,
                         std::vector<KeptGauge>* keep) const;
  // The load vertices' optima of each key bounded (and of the one-entry sub-keys of the
  // keys bounded), for the keys that contain it.
  mutable std::map<Tuple, std::vector<KeptGauge>> vertex_gauges_;  // guarded by mutex_.
  mutable std::atomic<long> evaluated_{0};
  mutable std::atomic<long> vertex_bounded_{0};
};

/// The referee's oracle (complete information): slot s indexes agent s's
/// hypotheses, each executed by agent s's true hand. GO maximises it.
class TrueHandsOracle final : public CachedOracle {
 public:
  /// @p sets: one per agent, in turn order (not owned; must outlive the oracle).
  TrueHandsOracle(std::vector<const HypothesisSet*> sets, const GraspMetric& metric,
                  WorkerPool* pool);
  int SlotSize(int slot) const override;
  double UpperBound(const Tuple& tuple) const override;
  /// The table bound of the prefix with each hypothesis of the next slot, with
  /// one pass over the tables and no allocation per entry.
  void UpperBoundsOfNext(const Tuple& prefix, std::vector<double>* out) const override;
  /// Slots of the same set, or of sets with the same hand and the same
  /// hypotheses (pose, joints and wrenches equal), are interchangeable: their
  /// tuples are evaluated in the order of Key (entries of each class ascending).
  bool Interchangeable(int slot_a, int slot_b) const override;
  /// The metric's bound of the union of the prefix's support tables with, for
  /// each later slot, the envelope of only its hypotheses compatible with every
  /// entry of the prefix (0 when a later slot has none: every completion collides).
  double UpperBoundOfCompletions(const Tuple& prefix, int total_slots) const override;
  /// Exact pairwise feasibility: false iff the two hands collide at the two
  /// hypotheses (HypothesesCollide, or one hypothesis used twice), the very test
  /// Compute applies. All pairs of every two slots are computed once, on the
  /// first call, in parallel (N_a x N_b collision checks per pair of slots).
  bool Compatible(int slot_a, int i, int slot_b, int j) const override;

 private:
  /// The tuple with its entries sorted ascending within each class of
  /// interchangeable slots.
  Tuple Key(const Tuple& tuple) const override;
  void Entries(const Tuple& tuple, std::vector<const Hand*>* hands,
               std::vector<const Hypothesis*>* grasps) const override;
  void ComputeCompatibility() const;
  std::vector<const HypothesisSet*> sets_;
  std::vector<int> class_of_;  // the lowest slot interchangeable with each slot.
  mutable std::once_flag compatibility_once_;
  // compatible_[a * M + b][i * N_b + j] for slots a < b.
  mutable std::vector<std::vector<std::uint8_t>> compatible_;
};

/// What agent x can compute alone: every slot indexes x's own hypotheses, all
/// executed by x's own hand, joined with a fixed context (the grasps x observed,
/// re-created with x's own hand). Slots are interchangeable (the cache is symmetric);
/// a tuple that repeats a hypothesis is infeasible (one pose, two hands).
///
/// Collision contract: a tuple is infeasible (kCollision) when one of its
/// hypotheses collides with another of them or with an observed grasp. Two
/// observed grasps that collide with each other do not make it infeasible: both
/// were executed, so their overlap is observation noise (it happens at
/// sigma_p = 5 mm with hands a few millimetres apart), and counting it would give
/// every option the same collision and leave the choice to the lowest index.
class OwnHandOracle final : public CachedOracle {
 public:
  /// @p own and @p context are not owned and must outlive the oracle.
  OwnHandOracle(const HypothesisSet* own, std::vector<const Hypothesis*> context,
                const GraspMetric& metric, WorkerPool* pool);
  int SlotSize(int slot) const override;
  double UpperBound(const Tuple& tuple) const override;
  /// UpperBound(prefix + {j}) for every j, from one table of the prefix and the context.
  void UpperBoundsOfNext(const Tuple& prefix, std::vector<double>* out) const override;
  double UpperBoundOfCompletions(const Tuple& prefix, int total_slots) const override;
  /// Every two slots (the key is the sorted tuple).
  bool Interchangeable(int, int) const override { return true; }
  /// Exact pairwise feasibility of two own hypotheses in different slots: false
  /// iff they are one hypothesis or the hand collides with itself at the two
  /// poses (HypothesesCollide, the very test Compute applies). Each pair is
  /// checked on its first query and remembered.
  bool Compatible(int slot_a, int i, int slot_b, int j) const override;

 protected:
  Tuple Key(const Tuple& tuple) const override;
  std::size_t ContextEntries() const override { return context_.size(); }
  /// From Compatible's cache of the pair.
  std::optional<bool> CachedCompatible(const Tuple& tuple, std::size_t a,
                                       std::size_t b) const override;

 private:
  void Entries(const Tuple& tuple, std::vector<const Hand*>* hands,
               std::vector<const Hypothesis*>* grasps) const override;
  const HypothesisSet* own_;
  std::vector<const Hypothesis*> context_;
  // compatible_[i * N + j] for i < j: 0 not yet checked, 1 compatible, 2 colliding.
  mutable std::vector<std::atomic<std::uint8_t>> compatible_;
};

}  // namespace cograsp
