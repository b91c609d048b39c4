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

/// out_j = sum_i at(j, i) r_i for j < n, @p at column-major n x 6 (A^T of a 6-row A): one
/// vectorised pass (avx2 clone where the CPU has it).
void TransposeTimes6(const double* at, const double* r, int n, double* out);

/// The dual simplex ratio test over n columns: ratio_j = max(0, d_j) / -a_j where
/// a_j < -pivot_tol, +inf elsewhere, written to @p ratio; returns the least ratio.
/// Branch-free (AVX2 where the CPU has it; the same values either way).
double DualRatios(const double* a, const double* d, int n, double pivot_tol, double* ratio);

/// Primal pricing over d_0..d_{n-1}: the first j with the least d_j among those below
/// -tol (Dantzig), or the first j with d_j < -tol (Bland); -1 if none (AVX2 where the CPU
/// has it; the same column either way).
int PrimalEnter(const double* d, int n, double tol, bool bland);
/// The entering column after DualRatios: among the columns with ratio <= cutoff, the one with
/// the most negative a_j (Bland: the first); -1 if none.
int DualEnter(const double* ratio, const double* a, int n, double cutoff, bool bland);

/// Revised simplex with an explicit basis inverse (m <= 8 rows). Solve(b) cold-starts with a
/// two-phase primal simplex; a later Solve(b') on the same A, c warm-starts from the last
/// optimal basis with the dual simplex (the basis stays dual feasible because only b
/// changed). A basis given by SuggestBasis (for instance the optimal basis of a similar
/// LP with other columns) is tried by the next Solve: refactored, then the dual simplex if
/// it is dual feasible, the primal simplex if it is primal feasible, else a cold start.
/// Pricing is Dantzig (primal) / scaled most-infeasible (dual), switching to
/// Bland's rule after kBlandAfter iterations of a solve, so degenerate problems cannot cycle.
/// The basis is refactored from scratch after every cold solve, every 100 warm pivots and
/// whenever the residual |B x_B - b| of a result is too large.
/// Not thread safe per object; use one object per thread (they are cheap).
class DenseSimplex {
 public:
  /// @pre 1 <= A.rows() <= 8; c.size() == A.cols().
  DenseSimplex(const Eigen::MatrixXd& A, const Eigen::VectorXd& c,
               SimplexTolerances tolerances = {});

  /// As a new object for @p A and @p c (the tolerances kept), reusing the memory.
  /// @pre 1 <= A.rows() <= 8; c.size() == A.cols().
  void Reset(const Eigen::Ref<const Eigen::MatrixXd>& A,
             const Eigen::Ref<const Eigen::VectorXd>& c);

  /// Solves for the right-hand side @p b (size A.rows()).
  SimplexStatus Solve(const Eigen::VectorXd& b);

  /// c^T x of the last optimal solve.
  double objective() const { return objective_; }

  /// x (size A.cols()) of the last optimal solve.
  Eigen::VectorXd solution() const;

  /// Column indices for the next Solve to start from (size A.rows()), replacing a warm
  /// basis. A singular or out-of-range basis, or one neither primal nor dual feasible,
  /// falls back to the cold start.
  void SuggestBasis(const std::vector<int>& basis);

  /// Makes @p basis (size A.rows(), structural columns) the warm basis of the next Solve if
  /// it is nonsingular and dual feasible (every reduced cost >= -optimality tolerance): the
  /// next Solve then runs the dual simplex from it. Returns false, the solver unchanged,
  /// otherwise. Any dual feasible basis is a valid start, since only b changes between
  /// solves; one whose duals y give a large b^T y (a lower bound on the optimum) is close.
  bool TryWarmBasis(const std::vector<int>& basis);

  /// As TryWarmBasis, with the basis inverse known (basis_inverse() of an earlier optimal
  /// solve on the same basis columns): no refactorisation.
  bool TryWarmBasis(const std::vector<int>& basis,
                    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 8, 8>& inverse);

  /// Solves for @p b from @p basis (size A.rows(), distinct structural columns) whose inverse
  /// B^-1 is known (@p inverse: for instance of the same columns in another LP): no
  /// refactorisation. The dual simplex if the basis is dual feasible, the primal simplex if
  /// B^-1 b >= 0; a bad basis or inverse (residual |B x_B - b| too large), or one neither
  /// primal nor dual feasible, falls back to Solve(b) without it.
  SimplexStatus SolveFrom(
      const std::vector<int>& basis,
      const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 8, 8>& inverse,
      const Eigen::VectorXd& b);

  /// B^-1 of the warm basis; meaningful only while has_basis().
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 8, 8>& basis_inverse() const {
    return Binv_;
  }

  /// Duals y = B^-T c_B of the warm basis (size A.rows()); meaningful only while
  /// has_basis(). For every dual feasible basis, b^T y <= the optimum for b.
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 8, 1> duals() const;

  /// The basis of the last optimal solve (row r's basic column); meaningful only while
  /// has_basis().
  const std::vector<int>& basis() const { return basis_; }

  /// True after an optimal solve whose basis is all structural and refactored: the next
  /// Solve warm-starts from it.
  bool has_basis() const { return warm_; }

  /// Suggested bases that gave the answer without a cold start, for tests and benchmarks.
  int suggestions_accepted() const { return suggestions_accepted_; }

  /// Simplex pivots done so far (all solves), for tests and benchmarks.
  int pivots() const { return pivots_; }

 private:
  using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 8, 8>;
  using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 8, 1>;

  SimplexStatus ColdSolve(const Eigen::VectorXd& b);
  SimplexStatus WarmSolve(const Eigen::VectorXd& b);
  SimplexStatus SuggestedSolve(const Eigen::VectorXd& b);
  SimplexStatus DualPhase(const Eigen::VectorXd& b);
  bool Refactor(const Eigen::VectorXd& b);
  void ComputeReducedCosts(bool phase_one);
  void TimesAt(const double* r, double* out) const;
  void ComputeRow(int row);
  void ComputeColumn(int col);
  SimplexStatus PrimalIterate(bool allow_artificials);
  SimplexStatus DualIterate();
  bool DriveOutArtificials();
  void Pivot(int row, int col);
  bool IsArtificial(int col) const { return col >= n_; }
  bool ResidualOk(const Eigen::VectorXd& b) const;
  bool AcceptIfDualFeasible(const std::vector<int>& basis, const SmallMatrix* inverse);
  void Finish();

  Eigen::MatrixXd A_;
  Eigen::MatrixXd At_;  // A^T (n x m, column-major): rows of B^-1 A as m axpys.
  Eigen::VectorXd c_;
  SimplexTolerances tol_;
  int m_ = 0;
  int n_ = 0;
  SmallMatrix Binv_;  // B^-1; artificial column i is art_sign_(i) e_i.
  SmallVector art_sign_;
  SmallVector x_;          // basic values B^-1 b.
  Eigen::VectorXd d_;      // reduced costs, size n + m.
  Eigen::VectorXd row_;    // row r of B^-1 [A | D], size n + m.
  Eigen::VectorXd ratio_;  // dual ratio test, size n.
  SmallVector column_;     // B^-1 a_j.
  std::vector<int> basis_;
  std::vector<int> saved_basis_;  // basis_ while a basis is tried (TryWarmBasis).
  Eigen::VectorXd zero_;          // m zeros (the right-hand side of a refactor without b).
  bool warm_ = false;             // basis_ is an optimal, all-structural, refactored basis.
  std::vector<int> suggested_;    // basis to try first in the next Solve; empty: none.
  double objective_ = 0.0;
  int pivots_ = 0;
  int suggestions_accepted_ = 0;
  int iterations_ = 0;  // in the current solve.
  int pivots_since_refactor_ = 0;
  int fresh_costs_ = -1;  // d_ as recomputed for phase 1 (1) or 2 (0), no pivot since; -1: updated
};

}  // namespace internal
}  // namespace cograsp
