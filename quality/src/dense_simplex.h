#pragma once
/// @file A small dense simplex solver for min c^T x s.t. A x = b, x >= 0 with a
/// handful of rows (the 6- and 7-row LPs of DESIGN §4.3). Internal to cograsp_quality.

#include <vector>

#include <Eigen/Core>

namespace cograsp {
namespace internal {

/// Tolerances of the dense simplex (data are O(1): unit-ish wrenches and task vertices).
struct SimplexTolerances {
  double pivot = 1e-9;        ///< smallest |pivot element| accepted.
  double feasibility = 1e-9;  ///< x_B >= -feasibility counts as feasible.
  double optimality = 1e-9;   ///< d_j >= -optimality counts as optimal.
};

/// Outcome of one solve.
enum class SimplexStatus { kOptimal, kInfeasible, kUnbounded, kIterationLimit };

/// Dense tableau simplex. Solve(b) cold-starts with a two-phase primal simplex; a later
/// Solve(b') on the same A, c warm-starts from the last optimal basis with the dual simplex
/// (the basis stays dual feasible because only b changed). Dantzig pricing, switching to
/// Bland's rule after a number of iterations so that degenerate problems cannot cycle.
/// Not thread safe per object; use one object per thread (they are cheap).
class DenseSimplex {
 public:
  /// @pre A has at most a few rows; c.size() == A.cols().
  DenseSimplex(const Eigen::MatrixXd& A, const Eigen::VectorXd& c,
               SimplexTolerances tolerances = {});

  /// Solves for the right-hand side @p b (size A.rows()).
  SimplexStatus Solve(const Eigen::VectorXd& b);

  /// c^T x of the last optimal solve.
  double objective() const { return objective_; }

  /// x (size A.cols()) of the last optimal solve.
  Eigen::VectorXd solution() const;

  /// Simplex pivots done so far (all solves), for tests and benchmarks.
  int pivots() const { return pivots_; }

 private:
  using Tableau = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  SimplexStatus ColdSolve(const Eigen::VectorXd& b);
  SimplexStatus WarmSolve(const Eigen::VectorXd& b);
  bool Refactor(const Eigen::VectorXd& b);
  void SetPhaseTwoCosts();
  SimplexStatus PrimalIterate(bool allow_artificials);
  SimplexStatus DualIterate();
  bool DriveOutArtificials();
  void Pivot(int row, int col);
  bool IsArtificial(int col) const { return col >= n_; }
  double Cost(int col) const { return IsArtificial(col) ? 0.0 : c_(col); }
  void Finish();

  Eigen::MatrixXd A_;
  Eigen::VectorXd c_;
  SimplexTolerances tol_;
  int m_ = 0;
  int n_ = 0;
  Tableau T_;             // m x (n + m): B^-1 [A | I].
  Eigen::VectorXd x_;     // basic values B^-1 b.
  Eigen::VectorXd d_;     // reduced costs, size n + m.
  std::vector<int> basis_;
  bool warm_ = false;     // basis_ is an optimal, all-structural basis.
  double objective_ = 0.0;
  int pivots_ = 0;
  int iterations_ = 0;    // in the current solve.
};

}  // namespace internal
}  // namespace cograsp
