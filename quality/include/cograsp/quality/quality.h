#pragma once
/// @file Grasp quality: force closure, epsilon (DESIGN §4.2) and Q-distance (DESIGN §4.3).
/// Every function is reentrant and safe to call from several threads at once.

#include <array>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "cograsp/quality/contact.h"
#include "cograsp/quality/task.h"

namespace cograsp {

namespace internal {
struct QDistanceState;  // defined in qdistance.cc
}  // namespace internal

/// Force closure needs the origin at least this far (relative to the largest wrench
/// norm) inside co(W); see quality/README.md, "Tolerances".
constexpr double kClosureTolerance = 1e-10;

/// Epsilon of a wrench set: radius of the largest origin-centred ball in co(W).
struct EpsilonResult {
  bool force_closure = false;  ///< 0 strictly inside co(W) and W spans R^6.
  double epsilon = 0.0;        ///< 0 when not force closure.
};

/// Task quality of a wrench set for one task.
struct TaskQuality {
  double rho = 0.0;             ///< d_Q^-(0, co W); 0 when not force closure.
  double signed_quality = 0.0;  ///< rho - d_Q^+ : positive iff force closure.
};

/// Epsilon, exact without the hull of all of W: an expanding polytope co(S), S a subset
/// of W grown by the support points of its nearest facet, until that facet has all of W
/// beneath it (a certificate checked on every call). Where the certificate cannot be
/// given (degenerate facets), reentrant qhull on growing subsets, joggled where exact
/// merging fails. Agrees with the full hull to 1e-9 times the largest wrench norm.
/// W not spanning R^6 (or fewer than 7 columns) is not force closure.
/// @throws std::runtime_error only if qhull fails even joggled on a full-rank set.
EpsilonResult ComputeEpsilon(const WrenchMatrix& wrenches);

/// rho_Q by the LP route: rho = min_k t_k = 1 / max_k gauge_{co W}(q_k), one gauge LP per
/// vertex of Q, except the vertices whose gauge an upper bound (the LP over a few columns of
/// W) shows to be below the largest one: they cannot change rho and are skipped. The value
/// is the one of solving every vertex (exact; closure decided as before).
double TaskRhoLp(const WrenchMatrix& wrenches, const Task& task);

/// rho_Q for several tasks at once (LP route): each distinct vertex among the tasks is
/// solved once (the background vertices are shared), in one warm-started sequence.
std::vector<double> TaskRhoLp(const WrenchMatrix& wrenches, const std::vector<Task>& tasks);

/// rho_Q by the LP route with warm starts between calls, for a caller that evaluates many
/// tasks or many related wrench sets in a row (the tasks of one grasp; the pairs that share
/// one hand's wrenches). Results equal TaskRhoLp's to 1e-9 relative to the wrench scale.
/// - The same wrench set as the previous call (equal size and values): the simplex goes on
///   from its last optimal basis, and vertices already solved for this set (the background
///   vertices that all standard tasks share) are not solved again.
/// - Another wrench set with the same number of columns: the first LP starts from the
///   optimal basis of the first LP of the previous set (same column indices: the shared
///   hand's wrenches keep their place when they come first in UniteWrenches); the dual
///   simplex runs from it if it is dual feasible, the primal if primal feasible, otherwise
///   that LP starts cold. The LPs after it warm-start from each other as in TaskRhoLp.
/// One object per thread: it is not safe to share an object between threads. A moved-from
/// object starts cold on its next call.
class QDistanceSolver {
 public:
  /// What the solver did so far, for tests and benchmarks.
  struct Stats {
    long lps = 0;              ///< vertex LPs solved.
    long cached = 0;           ///< vertex gauges taken from the previous calls' results.
    long suggested_bases = 0;  ///< new wrench sets offered the previous set's basis...
    long accepted_bases = 0;   ///< ...and those where it was feasible (no cold start).
    long pivots = 0;           ///< simplex pivots, all LPs (the bound LPs too).
    long hand_starts = 0;      ///< RhoPair LPs started from a basis of the shared hand.
    long skipped = 0;          ///< vertices whose LP an upper bound on their gauge made needless...
    long bound_lps = 0;        ///< ...and the small LPs solved for such bounds.
  };

  QDistanceSolver();
  ~QDistanceSolver();
  QDistanceSolver(QDistanceSolver&&) noexcept;
  QDistanceSolver& operator=(QDistanceSolver&&) noexcept;

  /// rho_Q(W) for one task.
  double Rho(const WrenchMatrix& wrenches, const Task& task);

  /// rho_Q(W) for several tasks (each distinct vertex solved once).
  std::vector<double> Rho(const WrenchMatrix& wrenches, const std::vector<Task>& tasks);

  /// rho_Q of the pair W = UniteWrenches(shared, other) (the shared hand's wrenches first),
  /// warm-started across the pairs that share @p shared: the vertex LPs of the shared hand
  /// alone are solved once per shared hand (kept until another shared hand comes) and their
  /// optimal bases kept. A basis of the shared hand is a facet y^T w = 1 of co(shared); when
  /// no wrench of @p other lies beyond it (w^T y <= 1), it is dual feasible for the pair, and
  /// the pair's LPs start from the one with the largest lower bound q^T y (no pivot at all
  /// where the vertex's ray hits that facet). Results equal TaskRhoLp(UniteWrenches(shared,
  /// other), task) to 1e-9 relative to the wrench scale.
  double RhoPair(const WrenchMatrix& shared, const WrenchMatrix& other, const Task& task);

  /// As RhoPair for several tasks (each distinct vertex solved once).
  std::vector<double> RhoPair(const WrenchMatrix& shared, const WrenchMatrix& other,
                              const std::vector<Task>& tasks);

  /// rho and the signed quality for one task: as EvaluateTask, with rho warm-started
  /// (d_Q^+, needed only when rho = 0, is a cold LP).
  TaskQuality Evaluate(const WrenchMatrix& wrenches, const Task& task);

  /// Forgets the wrench set, the cached gauges and the basis: the next call starts cold.
  void Reset();

  Stats stats() const;

 private:
  std::unique_ptr<internal::QDistanceState> state_;
};

/// The optimum of one vertex LP, gauge_{co W}(q) = min{1^T x : W x = q, x >= 0} (= 1 / t for
/// t = max{t : t q in co W}), with what a later LP over more columns can start from.
struct VertexGauge {
  bool optimal = false;  ///< false: q is outside the cone of W, or the LP failed.
  double gauge = 0.0;    ///< the optimum (meaningful only when optimal).
  /// The optimal basis (column indices of W, one per row); -1 when not optimal.
  std::array<int, 6> basis{{-1, -1, -1, -1, -1, -1}};
  /// Its duals y = B^-T 1: y^T q = gauge, and y^T w <= 1 for every column w of W (to the
  /// LP's tolerance). By weak duality, for any W' and s >= max_j y^T w'_j, s > 0:
  /// gauge_{co W'}(q) >= y^T q / s.
  Eigen::Matrix<double, 6, 1> duals = Eigen::Matrix<double, 6, 1>::Zero();
  /// B^-1 of the optimal basis (its columns' inverse, whatever their indices).
  Eigen::Matrix<double, 6, 6> inverse = Eigen::Matrix<double, 6, 6>::Zero();
};

/// The gauge LP of each column of @p vertices over @p wrenches, each with its optimal basis,
/// inverse and duals. Vertex k starts from starts[k] when that is optimal (its basis as
/// column indices of @p wrenches and that basis's inverse; for instance the optimum of the
/// same vertex over a subset of the columns, which stays primal feasible when columns are
/// added): the dual simplex if it is dual feasible, the primal simplex if it is primal
/// feasible, else as without a start. A vertex without a start warm-starts from the previous
/// vertex's optimal basis (the dual simplex), the first one cold. @p starts is empty (no
/// starts) or has one entry per vertex. The gauges equal TaskRhoLp's to the LP's tolerance;
/// which basis an LP starts from changes only round-off.
std::vector<VertexGauge> SolveVertexGauges(const WrenchMatrix& wrenches,
                                           const WrenchMatrix& vertices,
                                           const std::vector<VertexGauge>& starts);

/// d_Q^+(0, co W) by LP: 0 when 0 is in co(W).
double TaskDistancePlus(const WrenchMatrix& wrenches, const Task& task);

/// rho and the signed quality for one task (LP route).
TaskQuality EvaluateTask(const WrenchMatrix& wrenches, const Task& task);

/// Facets {x : n_j^T x <= b_j} of co(W) (unit n_j), from a full qhull hull.
struct HullFacets {
  Eigen::Matrix<double, 6, Eigen::Dynamic> normals;  ///< unit outward normals n_j.
  Eigen::VectorXd offsets;                           ///< b_j (> 0 iff 0 strictly inside).
  bool full_dimensional = false;                     ///< false: W does not span R^6.
};

/// The full convex hull of W by reentrant qhull: exact first (qhull's default merging,
/// Qx C-0 in 6-D), joggled (QJ) on a precision or topology error. W not spanning R^6 gives
/// full_dimensional = false and no facets. (GraspIt! always joggles: "Qx QJ C-0.0001".)
HullFacets ComputeHullFacets(const WrenchMatrix& wrenches);

/// rho_Q by the hull-facet route: min_j b_j / max_k n_j^T q_k (0 if not closure).
double TaskRhoFromHull(const HullFacets& hull, const Task& task);

/// Support function h_W(u) = max_i u^T w_i for each column u of @p directions.
Eigen::VectorXd SupportFunction(const WrenchMatrix& wrenches,
                                const Eigen::Matrix<double, 6, Eigen::Dynamic>& directions);

}  // namespace cograsp
