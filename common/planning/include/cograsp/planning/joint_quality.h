#pragma once
/// @file The joint quality of a tuple of grasps and the oracle interface the
/// post-planning strategies (DESIGN §6) are written against.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace cograsp {

/// Why a joint grasp has the quality it has.
enum class JointStatus : std::uint8_t {
  kOk,          ///< force closure; rho > 0.
  kNotClosure,  ///< feasible, but not force closure; rho = 0, signed = -d_Q^+.
  kCollision,   ///< two hands collide: infeasible.
};

/// "ok", "not_closure" or "collision".
const char* ToString(JointStatus status);

/// Quality of one joint grasp (a union of several grasps' contacts).
struct JointQuality {
  double rho = 0.0;             ///< task quality (or epsilon for NTS); 0 unless kOk.
  double signed_quality = 0.0;  ///< rho - d_Q^+; -infinity for kCollision.
  JointStatus status = JointStatus::kNotClosure;
};

/// A collision: rho 0, signed quality -infinity (it loses every tie).
JointQuality InfeasibleQuality();

/// True when @p a ranks strictly above @p b (DESIGN §4.5): larger rho, then larger
/// signed quality. So when every option has rho 0, a feasible option (signed
/// quality -d_Q^+, finite) ranks above every collision (-infinity), and among the
/// feasible ones the nearest to closure (smallest d_Q^+) ranks first. Two
/// collisions tie. (The lower index rule is applied by the callers.)
bool RanksAbove(const JointQuality& a, const JointQuality& b);

/// Indices of grasps, one per slot.
using Tuple = std::vector<int>;

/// Joint quality of tuples of grasp hypotheses, with exact upper bounds for
/// branch and bound (DESIGN §9). The meaning of a slot is the oracle's: for the
/// referee's GO, slot s indexes agent s's hypotheses (true hands); for an agent's
/// own planning, every slot indexes that agent's own hypotheses, evaluated with its
/// own hand, together with the grasps it has observed (a fixed context).
class JointQualityOracle {
 public:
  virtual ~JointQualityOracle() = default;

  /// Number of hypotheses slot @p slot may take.
  virtual int SlotSize(int slot) const = 0;

  /// Joint quality of @p tuple (one index per slot, tuple.size() slots).
  virtual JointQuality Evaluate(const Tuple& tuple) const = 0;

  /// Evaluates many tuples (implementations may use several threads).
  virtual std::vector<JointQuality> EvaluateBatch(const std::vector<Tuple>& tuples) const;

  /// An upper bound on Evaluate(tuple).rho; +infinity when none is known.
  virtual double UpperBound(const Tuple& tuple) const;

  /// UpperBound(prefix + {j}) for every index j of slot prefix.size(), in @p out
  /// (resized to that slot's size). The default calls UpperBound for each.
  virtual void UpperBoundsOfNext(const Tuple& prefix, std::vector<double>* out) const;

  /// Upper bounds on Evaluate(t).rho of each tuple, each at most UpperBound(t),
  /// that may cost more than UpperBound (but far less than Evaluate); an
  /// implementation may stop tightening a bound once it is below @p target. The
  /// default returns UpperBound of each.
  virtual std::vector<double> TighterUpperBounds(const std::vector<Tuple>& tuples,
                                                 double target) const;

  /// Upper bounds on Evaluate(t).rho of each tuple, each at most UpperBound(t), from
  /// part of the exact computation (for a task: one vertex LP of Q, see
  /// GraspMetric::VertexUpperBound), so usually close to the value for a fraction of
  /// Evaluate's cost. A pure function of each tuple (the same value whatever the
  /// batch or the thread count). The default returns UpperBound of each.
  virtual std::vector<double> VertexUpperBounds(const std::vector<Tuple>& tuples) const;

  /// True when slots @p slot_a and @p slot_b are interchangeable: they range over
  /// the same hypotheses, and Evaluate gives exactly the same value to two tuples
  /// that differ only by a permutation of the entries of interchangeable slots.
  /// An equivalence relation. A search then needs only the tuples whose entries
  /// ascend over each class of interchangeable slots (the lowest of their
  /// permutations). The default says false (for a != b).
  virtual bool Interchangeable(int slot_a, int slot_b) const;

  /// An upper bound on the rho of every completion of @p prefix to
  /// @p total_slots slots; +infinity when none is known.
  virtual double UpperBoundOfCompletions(const Tuple& prefix, int total_slots) const;

  /// False only when every tuple that holds index @p i in slot @p slot_a and
  /// index @p j in slot @p slot_b is infeasible (kCollision), so that a search
  /// may skip those tuples without evaluating them (exact: they rank last).
  /// The default knows nothing and says true.
  virtual bool Compatible(int slot_a, int i, int slot_b, int j) const;
};

/// An oracle over explicit values, for tests and for exported matrices:
/// one slot (a vector of qualities) or two slots (a matrix, row = slot 0).
/// Optional bounds (same shape) let tests exercise pruning.
class DenseOracle final : public JointQualityOracle {
 public:
  /// One slot: quality of each single grasp.
  explicit DenseOracle(std::vector<JointQuality> single);

  /// Two slots: values[i][j] for slot-0 index i and slot-1 index j.
  explicit DenseOracle(std::vector<std::vector<JointQuality>> pairs);

  /// Sets bounds[i][j] >= values[i][j].rho (two slots) used by UpperBound.
  void SetPairBounds(std::vector<std::vector<double>> bounds);

  int SlotSize(int slot) const override;
  JointQuality Evaluate(const Tuple& tuple) const override;
  double UpperBound(const Tuple& tuple) const override;

  /// Number of Evaluate calls so far (to check that pruning prunes).
  long evaluations() const { return evaluations_; }

 private:
  std::vector<std::vector<JointQuality>> values_;  // one row when single.
  std::vector<std::vector<double>> bounds_;
  bool single_ = false;
  mutable long evaluations_ = 0;
};

}  // namespace cograsp
