#include "dense_simplex.h"

#include <cmath>
#include <limits>

#include <Eigen/LU>

namespace cograsp {
namespace internal {

namespace {
// Pricing switches from Dantzig to Bland's rule after this many iterations of one solve.
constexpr int kBlandAfter = 50;
}  // namespace

DenseSimplex::DenseSimplex(const Eigen::MatrixXd& A, const Eigen::VectorXd& c,
                           SimplexTolerances tolerances)
    : A_(A), c_(c), tol_(tolerances), m_(static_cast<int>(A.rows())),
      n_(static_cast<int>(A.cols())) {
  T_.resize(m_, n_ + m_);
  x_.resize(m_);
  d_.resize(n_ + m_);
  basis_.assign(m_, 0);
}

Eigen::VectorXd DenseSimplex::solution() const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n_);
  for (int r = 0; r < m_; ++r) {
    if (!IsArtificial(basis_[r])) x(basis_[r]) = std::max(0.0, x_(r));
  }
  return x;
}

SimplexStatus DenseSimplex::Solve(const Eigen::VectorXd& b) {
  iterations_ = 0;
  if (warm_) {
    const SimplexStatus status = WarmSolve(b);
    if (status == SimplexStatus::kOptimal || status == SimplexStatus::kInfeasible) return status;
    iterations_ = 0;
  }
  return ColdSolve(b);
}

void DenseSimplex::Pivot(int row, int col) {
  const double inverse = 1.0 / T_(row, col);
  T_.row(row) *= inverse;
  x_(row) *= inverse;
  T_(row, col) = 1.0;
  for (int i = 0; i < m_; ++i) {
    if (i == row) continue;
    const double factor = T_(i, col);
    if (factor == 0.0) continue;
    T_.row(i) -= factor * T_.row(row);
    x_(i) -= factor * x_(row);
    T_(i, col) = 0.0;
  }
  const double dj = d_(col);
  if (dj != 0.0) d_ -= dj * T_.row(row).transpose();
  d_(col) = 0.0;
  basis_[row] = col;
  ++pivots_;
  ++iterations_;
}

void DenseSimplex::SetPhaseTwoCosts() {
  d_.head(n_) = c_;
  d_.tail(m_).setZero();
  for (int r = 0; r < m_; ++r) {
    const double cb = Cost(basis_[r]);
    if (cb != 0.0) d_ -= cb * T_.row(r).transpose();
  }
}

// Primal simplex on the current tableau and reduced costs d_. Artificial columns may
// enter only in phase 1 (allow_artificials).
SimplexStatus DenseSimplex::PrimalIterate(bool allow_artificials) {
  const int limit = 50 * (n_ + m_) + 100;
  const int cols = allow_artificials ? n_ + m_ : n_;
  while (iterations_ < limit) {
    const bool bland = iterations_ >= kBlandAfter;
    int enter = -1;
    double best = -tol_.optimality;
    for (int j = 0; j < cols; ++j) {
      if (d_(j) < best) {
        enter = j;
        if (bland) break;
        best = d_(j);
      }
    }
    if (enter < 0) return SimplexStatus::kOptimal;
    int leave = -1;
    double best_ratio = std::numeric_limits<double>::infinity();
    for (int r = 0; r < m_; ++r) {
      const double a = T_(r, enter);
      if (a <= tol_.pivot) continue;
      const double ratio = std::max(0.0, x_(r)) / a;
      bool take = leave < 0 || ratio < best_ratio - 1e-12;
      if (!take && ratio <= best_ratio + 1e-12) {
        take = bland ? basis_[r] < basis_[leave] : a > T_(leave, enter);
      }
      if (take) {
        best_ratio = std::min(best_ratio, ratio);
        leave = r;
      }
    }
    if (leave < 0) return SimplexStatus::kUnbounded;
    Pivot(leave, enter);
  }
  return SimplexStatus::kIterationLimit;
}

// Dual simplex on a dual-feasible tableau (structural columns only may enter).
SimplexStatus DenseSimplex::DualIterate() {
  const int limit = 50 * (n_ + m_) + 100;
  while (iterations_ < limit) {
    const bool bland = iterations_ >= kBlandAfter;
    int leave = -1;
    double most_negative = -tol_.feasibility;
    for (int r = 0; r < m_; ++r) {
      if (x_(r) >= -tol_.feasibility) continue;
      if (bland) {
        if (leave < 0 || basis_[r] < basis_[leave]) leave = r;
      } else if (x_(r) < most_negative) {
        most_negative = x_(r);
        leave = r;
      }
    }
    if (leave < 0) return SimplexStatus::kOptimal;
    int enter = -1;
    double best_ratio = std::numeric_limits<double>::infinity();
    for (int j = 0; j < n_; ++j) {
      const double a = T_(leave, j);
      if (a >= -tol_.pivot) continue;
      const double ratio = std::max(0.0, d_(j)) / -a;
      if (enter < 0 || ratio < best_ratio - 1e-12 ||
          (ratio <= best_ratio + 1e-12 && !bland && -a > -T_(leave, enter))) {
        best_ratio = std::min(best_ratio, ratio);
        enter = j;
      }
    }
    if (enter < 0) return SimplexStatus::kInfeasible;
    Pivot(leave, enter);
  }
  return SimplexStatus::kIterationLimit;
}

// Recomputes T_, x_ and d_ from scratch for the current basis (removes drift).
bool DenseSimplex::Refactor(const Eigen::VectorXd& b) {
  Eigen::MatrixXd B(m_, m_);
  for (int r = 0; r < m_; ++r) {
    if (IsArtificial(basis_[r])) {
      B.col(r) = Eigen::VectorXd::Unit(m_, basis_[r] - n_);
    } else {
      B.col(r) = A_.col(basis_[r]);
    }
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(B);
  const double det = std::abs(lu.determinant());
  if (!(det > 1e-14)) return false;
  T_.leftCols(n_) = lu.solve(A_);
  T_.rightCols(m_) = lu.inverse();
  x_ = lu.solve(b);
  for (int r = 0; r < m_; ++r) {
    T_.col(basis_[r]).setZero();
    T_(r, basis_[r]) = 1.0;
  }
  SetPhaseTwoCosts();
  for (int r = 0; r < m_; ++r) d_(basis_[r]) = 0.0;
  return true;
}

SimplexStatus DenseSimplex::WarmSolve(const Eigen::VectorXd& b) {
  if (!Refactor(b)) return SimplexStatus::kIterationLimit;
  for (int j = 0; j < n_; ++j) {
    if (d_(j) < -tol_.optimality) return SimplexStatus::kIterationLimit;  // lost dual feasibility
  }
  const SimplexStatus status = DualIterate();
  if (status == SimplexStatus::kOptimal) Finish();
  if (status == SimplexStatus::kInfeasible) warm_ = true;  // basis stays dual feasible
  return status;
}

// After phase 1: pivot basic artificials (at zero level) out for structural columns.
bool DenseSimplex::DriveOutArtificials() {
  for (int r = 0; r < m_; ++r) {
    if (!IsArtificial(basis_[r])) continue;
    int best = -1;
    for (int j = 0; j < n_; ++j) {
      if (std::abs(T_(r, j)) > tol_.pivot &&
          (best < 0 || std::abs(T_(r, j)) > std::abs(T_(r, best)))) {
        best = j;
      }
    }
    if (best < 0) return false;  // redundant row
    Pivot(r, best);
  }
  return true;
}

SimplexStatus DenseSimplex::ColdSolve(const Eigen::VectorXd& b) {
  warm_ = false;
  T_.leftCols(n_) = A_;
  T_.rightCols(m_).setIdentity();
  x_ = b;
  for (int r = 0; r < m_; ++r) {
    if (b(r) < 0.0) {
      T_.row(r).head(n_) *= -1.0;
      x_(r) = -b(r);
    }
    basis_[r] = n_ + r;
  }
  // Phase 1: minimise the sum of artificials.
  d_.head(n_) = -T_.leftCols(n_).colwise().sum().transpose();
  d_.tail(m_).setZero();
  SimplexStatus status = PrimalIterate(true);
  if (status != SimplexStatus::kOptimal) return status;
  double infeasibility = 0.0;
  for (int r = 0; r < m_; ++r) {
    if (IsArtificial(basis_[r])) infeasibility += std::abs(x_(r));
  }
  const double scale = 1.0 + b.lpNorm<Eigen::Infinity>();
  if (infeasibility > tol_.feasibility * scale) return SimplexStatus::kInfeasible;
  const bool full_rank = DriveOutArtificials();
  // Phase 2 (basic artificials of redundant rows stay at zero: never re-enter).
  SetPhaseTwoCosts();
  for (int r = 0; r < m_; ++r) d_(basis_[r]) = 0.0;
  status = PrimalIterate(false);
  if (status != SimplexStatus::kOptimal) return status;
  if (full_rank && Refactor(b)) {
    // Clean up drift: a few more primal pivots if the refactored tableau asks for them.
    bool primal_ok = true;
    for (int r = 0; r < m_; ++r) primal_ok = primal_ok && x_(r) >= -tol_.feasibility;
    if (primal_ok) status = PrimalIterate(false);
  }
  if (status == SimplexStatus::kOptimal) {
    Finish();
    warm_ = full_rank;
  }
  return status;
}

void DenseSimplex::Finish() {
  objective_ = 0.0;
  for (int r = 0; r < m_; ++r) objective_ += Cost(basis_[r]) * std::max(0.0, x_(r));
  warm_ = true;
  for (int r = 0; r < m_; ++r) warm_ = warm_ && !IsArtificial(basis_[r]);
}

}  // namespace internal
}  // namespace cograsp
