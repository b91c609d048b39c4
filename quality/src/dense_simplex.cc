#include "dense_simplex.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/LU>

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#include <immintrin.h>
// An AVX2 version beside the portable one, chosen at load time by the CPU (no -march).
#define COGRASP_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define COGRASP_AVX2_CLONES
#endif

namespace cograsp {
namespace internal {

namespace {
// Pricing switches from Dantzig to Bland's rule after this many iterations of one solve.
constexpr int kBlandAfter = 50;
// Warm solves refactor the basis from scratch after this many pivots.
constexpr int kRefactorEvery = 100;
// Ratios closer than this count as ties.
constexpr double kTie = 1e-12;

// out = M v (m x m, column-major with leading dimension m): plain loops, cheaper than a
// general matrix-vector call at this size; fixed-size (unrolled) for the 6- and 7-row LPs.
template <int M>
inline void SmallTimesFixed(const double* matrix, const double* v, double* out) {
  double sum[M];
  for (int i = 0; i < M; ++i) sum[i] = matrix[i] * v[0];
  for (int k = 1; k < M; ++k) {
    for (int i = 0; i < M; ++i) sum[i] += matrix[k * M + i] * v[k];
  }
  for (int i = 0; i < M; ++i) out[i] = sum[i];
}

inline void SmallTimes(const double* matrix, const double* v, int m, double* out) {
  if (m == 6) return SmallTimesFixed<6>(matrix, v, out);
  if (m == 7) return SmallTimesFixed<7>(matrix, v, out);
  for (int i = 0; i < m; ++i) out[i] = matrix[i] * v[0];
  for (int k = 1; k < m; ++k) {
    for (int i = 0; i < m; ++i) out[i] += matrix[k * m + i] * v[k];
  }
}

// out = M^T v.
template <int M>
inline void SmallTransposeTimesFixed(const double* matrix, const double* v, double* out) {
  for (int k = 0; k < M; ++k) {
    double sum = matrix[k * M] * v[0];
    for (int i = 1; i < M; ++i) sum += matrix[k * M + i] * v[i];
    out[k] = sum;
  }
}

inline void SmallTransposeTimes(const double* matrix, const double* v, int m, double* out) {
  if (m == 6) return SmallTransposeTimesFixed<6>(matrix, v, out);
  if (m == 7) return SmallTransposeTimesFixed<7>(matrix, v, out);
  for (int k = 0; k < m; ++k) {
    double sum = matrix[k * m] * v[0];
    for (int i = 1; i < m; ++i) sum += matrix[k * m + i] * v[i];
    out[k] = sum;
  }
}

// The pivot's update of B^-1: row `row` divided by the pivot, every other row i minus
// column[i] times the new row; column by column (contiguous).
template <int M>
inline void UpdateInverseFixed(double* binv, const double* column, int row, double pivot) {
  for (int c = 0; c < M; ++c) {
    double* entries = binv + c * M;
    const double scaled = entries[row] / pivot;
    for (int i = 0; i < M; ++i) entries[i] -= column[i] * scaled;
    entries[row] = scaled;
  }
}

inline void UpdateInverse(double* binv, const double* column, int row, double pivot, int m) {
  if (m == 6) return UpdateInverseFixed<6>(binv, column, row, pivot);
  if (m == 7) return UpdateInverseFixed<7>(binv, column, row, pivot);
  for (int c = 0; c < m; ++c) {
    double* entries = binv + c * m;
    const double scaled = entries[row] / pivot;
    for (int i = 0; i < m; ++i) entries[i] -= column[i] * scaled;
    entries[row] = scaled;
  }
}

// a (m x n, column stride @p stride) into copy (m x n, packed) and transpose (n x m):
// plain loops, cheaper than Eigen's strided transpose copy; unrolled for M = 6.
// @p m is used only when M is Eigen::Dynamic.
template <int M>
void CopyAndTranspose(const double* a, Eigen::Index stride, int n, double* copy, double* transpose,
                      int m = M) {
  if (M != Eigen::Dynamic) m = M;  // a compile-time bound for the fixed size
  for (int j = 0; j < n; ++j) {
    const double* source = a + j * stride;
    for (int i = 0; i < m; ++i) {
      copy[j * m + i] = source[i];
      transpose[i * n + j] = source[i];
    }
  }
}
}  // namespace

DenseSimplex::DenseSimplex(const Eigen::MatrixXd& A, const Eigen::VectorXd& c,
                           SimplexTolerances tolerances)
    : tol_(tolerances) {
  Reset(A, c);
}

void DenseSimplex::Reset(const Eigen::Ref<const Eigen::MatrixXd>& A,
                         const Eigen::Ref<const Eigen::VectorXd>& c) {
  m_ = static_cast<int>(A.rows());
  n_ = static_cast<int>(A.cols());
  A_.resize(m_, n_);  // no reallocation when the size is unchanged
  At_.resize(n_, m_);
  if (m_ == 6) {
    CopyAndTranspose<6>(A.data(), A.outerStride(), n_, A_.data(), At_.data());
  } else {
    CopyAndTranspose<Eigen::Dynamic>(A.data(), A.outerStride(), n_, A_.data(), At_.data(), m_);
  }
  c_ = c;
  Binv_.resize(m_, m_);
  art_sign_ = SmallVector::Ones(m_);
  x_.resize(m_);
  d_.resize(n_ + m_);
  row_.resize(n_ + m_);
  ratio_.resize(n_);
  column_.resize(m_);
  basis_.assign(m_, 0);
  zero_.setZero(m_);
  warm_ = false;
  suggested_.clear();
  objective_ = 0.0;
  pivots_ = 0;
  suggestions_accepted_ = 0;
  iterations_ = 0;
  pivots_since_refactor_ = 0;
  fresh_costs_ = -1;
}

Eigen::VectorXd DenseSimplex::solution() const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n_);
  for (int r = 0; r < m_; ++r) {
    if (!IsArtificial(basis_[r])) x(basis_[r]) = std::max(0.0, x_(r));
  }
  return x;
}

void DenseSimplex::SuggestBasis(const std::vector<int>& basis) {
  suggested_ = basis;
  warm_ = false;
}

bool DenseSimplex::TryWarmBasis(const std::vector<int>& basis) {
  return AcceptIfDualFeasible(basis, nullptr);
}

bool DenseSimplex::TryWarmBasis(const std::vector<int>& basis, const SmallMatrix& inverse) {
  if (inverse.rows() != m_ || inverse.cols() != m_) return false;
  return AcceptIfDualFeasible(basis, &inverse);
}

// Takes @p basis (refactored, or with the given inverse) as the warm basis if it is dual
// feasible; else restores the previous state.
bool DenseSimplex::AcceptIfDualFeasible(const std::vector<int>& basis, const SmallMatrix* inverse) {
  if (static_cast<int>(basis.size()) != m_) return false;
  for (std::size_t r = 0; r < basis.size(); ++r) {
    if (basis[r] < 0 || basis[r] >= n_) return false;
    for (std::size_t u = 0; u < r; ++u) {
      if (basis[u] == basis[r]) return false;
    }
  }
  saved_basis_ = basis_;
  const SmallMatrix old_binv = Binv_;
  const bool old_warm = warm_;
  const int old_since = pivots_since_refactor_;
  basis_ = basis;
  bool feasible = true;
  if (inverse != nullptr) {
    Binv_ = *inverse;
    ComputeReducedCosts(false);
    pivots_since_refactor_ = 0;
  } else {
    feasible = Refactor(zero_);
  }
  for (int j = 0; j < n_ && feasible; ++j) feasible = d_(j) >= -tol_.optimality;
  if (!feasible) {
    basis_ = saved_basis_;
    Binv_ = old_binv;
    warm_ = old_warm;
    pivots_since_refactor_ = old_since;
    fresh_costs_ = -1;
    if (warm_) ComputeReducedCosts(false);
    return false;
  }
  suggested_.clear();
  warm_ = true;
  return true;
}

Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 8, 1> DenseSimplex::duals() const {
  SmallVector cost_basic(m_);
  for (int r = 0; r < m_; ++r) cost_basic(r) = IsArtificial(basis_[r]) ? 0.0 : c_(basis_[r]);
  SmallVector y(m_);
  SmallTransposeTimes(Binv_.data(), cost_basic.data(), m_, y.data());
  return y;
}

SimplexStatus DenseSimplex::Solve(const Eigen::VectorXd& b) {
  iterations_ = 0;
  if (!suggested_.empty()) {
    const SimplexStatus status = SuggestedSolve(b);
    suggested_.clear();
    if (status == SimplexStatus::kOptimal || status == SimplexStatus::kInfeasible) {
      ++suggestions_accepted_;
      return status;
    }
    iterations_ = 0;
  } else if (warm_) {
    const SimplexStatus status = WarmSolve(b);
    if (status == SimplexStatus::kOptimal || status == SimplexStatus::kInfeasible) return status;
    iterations_ = 0;
  }
  return ColdSolve(b);
}

namespace {

// out_j = sum_i at(j, i) r_i for j < n, at column-major n x M: one pass over the columns of
// A^T, vectorised over j (the sum over i in the same order in every lane and clone, so the
// results do not depend on the instruction set).
template <int M>
inline __attribute__((always_inline)) void RowTimesAImpl(const double* at, const double* r, int n,
                                                         double* out) {
  double rr[M];
  for (int i = 0; i < M; ++i) rr[i] = r[i];
  for (int j = 0; j < n; ++j) {
    double sum = at[j] * rr[0];
    for (int i = 1; i < M; ++i) sum += at[i * n + j] * rr[i];
    out[j] = sum;
  }
}

COGRASP_AVX2_CLONES void RowTimesA6(const double* at, const double* r, int n, double* out) {
  RowTimesAImpl<6>(at, r, n, out);
}

COGRASP_AVX2_CLONES void RowTimesA7(const double* at, const double* r, int n, double* out) {
  RowTimesAImpl<7>(at, r, n, out);
}

// The dual ratio test over the n structural columns: ratio_j = max(0, d_j) / -a_j for the
// columns with a_j < -pivot_tol (+inf for the others), written to @p ratio; returns the
// least ratio. Branch-free; with AVX2 four columns at a time. The same values in every
// version (divisions and minima are exact).
double DualRatiosDefault(const double* a, const double* d, int n, double pivot_tol, double* ratio) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double least = kInf;
  for (int j = 0; j < n; ++j) {
    const double minus_a = -a[j];
    const double value = minus_a > pivot_tol ? std::max(0.0, d[j]) / minus_a : kInf;
    ratio[j] = value;
    least = std::min(least, value);
  }
  return least;
}

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
__attribute__((target("avx2"))) double DualRatiosAvx2(const double* a, const double* d, int n,
                                                      double pivot_tol, double* ratio) {
  const __m256d zero = _mm256_setzero_pd();
  const __m256d tol = _mm256_set1_pd(pivot_tol);
  const __m256d inf = _mm256_set1_pd(std::numeric_limits<double>::infinity());
  __m256d least4 = inf;
  int j = 0;
  for (; j + 4 <= n; j += 4) {
    const __m256d minus_a = _mm256_sub_pd(zero, _mm256_loadu_pd(a + j));
    const __m256d reduced = _mm256_max_pd(_mm256_loadu_pd(d + j), zero);
    const __m256d value = _mm256_div_pd(reduced, _mm256_max_pd(minus_a, tol));
    const __m256d mask = _mm256_cmp_pd(minus_a, tol, _CMP_GT_OQ);
    const __m256d selected = _mm256_blendv_pd(inf, value, mask);
    _mm256_storeu_pd(ratio + j, selected);
    least4 = _mm256_min_pd(least4, selected);
  }
  double lanes[4];
  _mm256_storeu_pd(lanes, least4);
  const double least = std::min(std::min(lanes[0], lanes[1]), std::min(lanes[2], lanes[3]));
  return std::min(least, DualRatiosDefault(a + j, d + j, n - j, pivot_tol, ratio + j));
}
#endif

// The entering column of the dual ratio test: among the columns with ratio <= cutoff, the
// one with the most negative a_j (Bland: the first).
int DualEnterDefault(const double* ratio, const double* a, int begin, int n, double cutoff,
                     bool bland, int enter) {
  for (int j = begin; j < n; ++j) {
    if (!(ratio[j] <= cutoff)) continue;
    if (bland) return enter < 0 ? j : enter;
    if (enter < 0 || a[j] < a[enter]) enter = j;
  }
  return enter;
}

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
__attribute__((target("avx2"))) int DualEnterAvx2(const double* ratio, const double* a, int n,
                                                  double cutoff, bool bland) {
  const __m256d limit = _mm256_set1_pd(cutoff);
  int enter = -1;
  int j = 0;
  for (; j + 4 <= n; j += 4) {
    int mask = _mm256_movemask_pd(_mm256_cmp_pd(_mm256_loadu_pd(ratio + j), limit, _CMP_LE_OQ));
    while (mask != 0) {
      const int k = j + __builtin_ctz(static_cast<unsigned>(mask));
      mask &= mask - 1;
      if (bland) return k;
      if (enter < 0 || a[k] < a[enter]) enter = k;
    }
  }
  return DualEnterDefault(ratio, a, j, n, cutoff, bland, enter);
}
#endif

// Primal pricing over d_begin..d_{n-1}: the first j with the least d_j among those below
// best (Dantzig), or the first j with d_j < best (Bland); else @p enter. NaNs never enter.
int PrimalEnterDefault(const double* d, int begin, int n, bool bland, int enter, double best) {
  for (int j = begin; j < n; ++j) {
    if (d[j] < best) {
      if (bland) return j;
      enter = j;
      best = d[j];
    }
  }
  return enter;
}

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
// As PrimalEnterDefault (the same column): the least value four columns at a time, then the
// first column that has it.
__attribute__((target("avx2"))) int PrimalEnterAvx2(const double* d, int n, double tol,
                                                    bool bland) {
  const int blocks = n / 4 * 4;
  if (bland) {
    const __m256d limit = _mm256_set1_pd(-tol);
    for (int j = 0; j < blocks; j += 4) {
      const int mask = _mm256_movemask_pd(_mm256_cmp_pd(_mm256_loadu_pd(d + j), limit, _CMP_LT_OQ));
      if (mask != 0) return j + __builtin_ctz(static_cast<unsigned>(mask));
    }
    return PrimalEnterDefault(d, blocks, n, true, -1, -tol);
  }
  __m256d least4 = _mm256_set1_pd(-tol);
  for (int j = 0; j < blocks; j += 4) {
    least4 = _mm256_min_pd(_mm256_loadu_pd(d + j), least4);  // a NaN lane keeps least4
  }
  double lanes[4];
  _mm256_storeu_pd(lanes, least4);
  double least = -tol;
  for (const double lane : lanes) least = lane < least ? lane : least;
  for (int j = blocks; j < n; ++j) least = d[j] < least ? d[j] : least;
  if (!(least < -tol)) return -1;
  const __m256d target = _mm256_set1_pd(least);
  for (int j = 0; j < blocks; j += 4) {
    const int mask = _mm256_movemask_pd(_mm256_cmp_pd(_mm256_loadu_pd(d + j), target, _CMP_EQ_OQ));
    if (mask != 0) return j + __builtin_ctz(static_cast<unsigned>(mask));
  }
  for (int j = blocks; j < n; ++j) {
    if (d[j] == least) return j;
  }
  return -1;
}
#endif

// d -= step * row over n entries.
COGRASP_AVX2_CLONES void SubtractScaled(double* __restrict d, const double* __restrict row, int n,
                                        double step) {
  for (int j = 0; j < n; ++j) d[j] -= step * row[j];
}

}  // namespace

void TransposeTimes6(const double* at, const double* r, int n, double* out) {
  RowTimesA6(at, r, n, out);
}

double DualRatios(const double* a, const double* d, int n, double pivot_tol, double* ratio) {
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2) return DualRatiosAvx2(a, d, n, pivot_tol, ratio);
#endif
  return DualRatiosDefault(a, d, n, pivot_tol, ratio);
}

int PrimalEnter(const double* d, int n, double tol, bool bland) {
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2) return PrimalEnterAvx2(d, n, tol, bland);
#endif
  return PrimalEnterDefault(d, 0, n, bland, -1, -tol);
}

int DualEnter(const double* ratio, const double* a, int n, double cutoff, bool bland) {
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2) return DualEnterAvx2(ratio, a, n, cutoff, bland);
#endif
  return DualEnterDefault(ratio, a, 0, n, cutoff, bland, -1);
}

// out_j = a_j^T r for the n structural columns.
void DenseSimplex::TimesAt(const double* r, double* out) const {
  if (m_ == 6) {
    RowTimesA6(At_.data(), r, n_, out);
  } else if (m_ == 7) {
    RowTimesA7(At_.data(), r, n_, out);
  } else {
    Eigen::Map<Eigen::VectorXd>(out, n_).noalias() = At_ * Eigen::Map<const Eigen::VectorXd>(r, m_);
  }
}

// row_ = e_r^T B^-1 [A | D].
void DenseSimplex::ComputeRow(int row) {
  SmallVector r = Binv_.row(row).transpose();
  TimesAt(r.data(), row_.data());
  for (int i = 0; i < m_; ++i) row_(n_ + i) = Binv_(row, i) * art_sign_(i);
}

// column_ = B^-1 a_col.
void DenseSimplex::ComputeColumn(int col) {
  if (IsArtificial(col)) {
    column_ = Binv_.col(col - n_) * art_sign_(col - n_);
  } else {
    SmallTimes(Binv_.data(), A_.col(col).data(), m_, column_.data());
  }
}

// Pivot on (row, col); row_ must hold row @p row and column_ column @p col.
void DenseSimplex::Pivot(int row, int col) {
  const double pivot = column_(row);
  const double dual_step = d_(col) / row_(col);
  SubtractScaled(d_.data(), row_.data(), n_ + m_, dual_step);
  d_(col) = 0.0;
  const double primal_step = x_(row) / pivot;
  for (int i = 0; i < m_; ++i) x_(i) -= primal_step * column_(i);
  x_(row) = primal_step;
  UpdateInverse(Binv_.data(), column_.data(), row, pivot, m_);
  basis_[row] = col;
  fresh_costs_ = -1;
  ++pivots_;
  ++pivots_since_refactor_;
  ++iterations_;
}

// Reduced costs d = c - A^T y, y = B^-T c_B, for phase 1 (artificials cost 1) or 2.
void DenseSimplex::ComputeReducedCosts(bool phase_one) {
  SmallVector cost_basic(m_);
  for (int r = 0; r < m_; ++r) {
    const int j = basis_[r];
    cost_basic(r) = IsArtificial(j) ? (phase_one ? 1.0 : 0.0) : (phase_one ? 0.0 : c_(j));
  }
  SmallVector y(m_);
  SmallTransposeTimes(Binv_.data(), cost_basic.data(), m_, y.data());
  TimesAt(y.data(), d_.data());  // d_j = a_j^T y
  if (phase_one) {
    d_.head(n_) = -d_.head(n_);
  } else {
    d_.head(n_) = c_ - d_.head(n_);
  }
  for (int i = 0; i < m_; ++i) d_(n_ + i) = (phase_one ? 1.0 : 0.0) - art_sign_(i) * y(i);
  for (int r = 0; r < m_; ++r) d_(basis_[r]) = 0.0;
  fresh_costs_ = phase_one ? 1 : 0;
}

// Primal simplex from a primal feasible basis. Artificial columns may enter only in
// phase 1 (allow_artificials; phase 1 also ends as soon as no artificial is basic, its
// objective then being 0). The reduced costs are updated at each pivot and drift; before
// an answer (optimal, unbounded) rests on them they are recomputed from B^-1, and the
// iteration goes on if the fresh ones disagree.
SimplexStatus DenseSimplex::PrimalIterate(bool allow_artificials) {
  const int limit = 50 * (n_ + m_) + 100;
  const int cols = allow_artificials ? n_ + m_ : n_;
  bool fresh = fresh_costs_ == (allow_artificials ? 1 : 0);  // d_ recomputed since the last pivot
  while (iterations_ < limit) {
    if (allow_artificials) {
      bool artificial_basic = false;
      for (int r = 0; r < m_ && !artificial_basic; ++r) artificial_basic = IsArtificial(basis_[r]);
      if (!artificial_basic) return SimplexStatus::kOptimal;
    }
    const bool bland = iterations_ >= kBlandAfter;
    const int enter = PrimalEnter(d_.data(), cols, tol_.optimality, bland);
    if (enter < 0) {
      if (fresh) return SimplexStatus::kOptimal;
      ComputeReducedCosts(allow_artificials);
      fresh = true;
      continue;
    }
    ComputeColumn(enter);
    int leave = -1;
    double best_ratio = std::numeric_limits<double>::infinity();
    for (int r = 0; r < m_; ++r) {
      const double a = column_(r);
      if (a <= tol_.pivot) continue;
      const double ratio = std::max(0.0, x_(r)) / a;
      bool take = leave < 0 || ratio < best_ratio - kTie;
      if (!take && ratio <= best_ratio + kTie) {
        take = bland ? basis_[r] < basis_[leave] : a > column_(leave);
      }
      if (take) {
        best_ratio = std::min(best_ratio, ratio);
        leave = r;
      }
    }
    if (leave < 0) {
      if (fresh) return SimplexStatus::kUnbounded;
      ComputeReducedCosts(allow_artificials);
      fresh = true;
      continue;
    }
    ComputeRow(leave);
    Pivot(leave, enter);
    fresh = false;
  }
  return SimplexStatus::kIterationLimit;
}

// Dual simplex from a dual feasible basis (structural columns only may enter).
SimplexStatus DenseSimplex::DualIterate() {
  const int limit = 50 * (n_ + m_) + 100;
  while (iterations_ < limit) {
    const bool bland = iterations_ >= kBlandAfter;
    int leave = -1;
    double best_score = 0.0;
    for (int r = 0; r < m_; ++r) {
      if (x_(r) >= -tol_.feasibility) continue;
      if (bland) {
        if (leave < 0 || basis_[r] < basis_[leave]) leave = r;
        continue;
      }
      // Infeasibility scaled by the row norm of B^-1 (a cheap dual steepest edge).
      double row_norm = 0.0;
      for (int c = 0; c < m_; ++c) row_norm += Binv_(r, c) * Binv_(r, c);
      const double score = x_(r) * x_(r) / (1e-12 + row_norm);
      if (score > best_score) {
        best_score = score;
        leave = r;
      }
    }
    if (leave < 0) return SimplexStatus::kOptimal;
    ComputeRow(leave);
    // Entering: the least ratio; among the ratios within kTie of it, the largest |a_j|
    // (Bland: the first).
    const double least = DualRatios(row_.data(), d_.data(), n_, tol_.pivot, ratio_.data());
    if (!(least < std::numeric_limits<double>::infinity())) return SimplexStatus::kInfeasible;
    const int enter = DualEnter(ratio_.data(), row_.data(), n_, least + kTie, bland);
    ComputeColumn(enter);
    Pivot(leave, enter);
  }
  return SimplexStatus::kIterationLimit;
}

// Recomputes B^-1, x_B and the phase-2 reduced costs for the current basis.
bool DenseSimplex::Refactor(const Eigen::VectorXd& b) {
  SmallMatrix B(m_, m_);
  for (int r = 0; r < m_; ++r) {
    const int j = basis_[r];
    if (IsArtificial(j)) {
      B.col(r) = SmallVector::Unit(m_, j - n_) * art_sign_(j - n_);
    } else {
      B.col(r) = A_.col(j);
    }
  }
  // B^-1 unless B is singular; fixed size for m = 6 (unrolled, no dynamic-size dispatch).
  auto invert = [this](const auto& lu) {
    if (!(std::abs(lu.determinant()) > 1e-14)) return false;
    Binv_ = lu.inverse();
    return true;
  };
  using Fixed = Eigen::Matrix<double, 6, 6>;
  const bool regular = m_ == 6 ? invert(Eigen::PartialPivLU<Fixed>(Fixed(B)))
                               : invert(Eigen::PartialPivLU<SmallMatrix>(B));
  if (!regular) return false;
  SmallTimes(Binv_.data(), b.data(), m_, x_.data());
  ComputeReducedCosts(false);
  pivots_since_refactor_ = 0;
  return true;
}

bool DenseSimplex::ResidualOk(const Eigen::VectorXd& b) const {
  SmallVector residual = b;
  for (int r = 0; r < m_; ++r) {
    if (IsArtificial(basis_[r])) return false;
    residual -= A_.col(basis_[r]) * x_(r);
  }
  return residual.lpNorm<Eigen::Infinity>() <= 1e-10 * (1.0 + b.lpNorm<Eigen::Infinity>());
}

SimplexStatus DenseSimplex::WarmSolve(const Eigen::VectorXd& b) {
  // Only b changed: the basis stays dual feasible and x_B = B^-1 b.
  if (pivots_since_refactor_ >= kRefactorEvery) {
    if (!Refactor(b)) return SimplexStatus::kIterationLimit;
  } else {
    SmallTimes(Binv_.data(), b.data(), m_, x_.data());
  }
  return DualPhase(b);
}

SimplexStatus DenseSimplex::SolveFrom(const std::vector<int>& basis, const SmallMatrix& inverse,
                                      const Eigen::VectorXd& b) {
  bool usable =
      static_cast<int>(basis.size()) == m_ && inverse.rows() == m_ && inverse.cols() == m_;
  for (std::size_t r = 0; r < basis.size() && usable; ++r) {
    usable = basis[r] >= 0 && basis[r] < n_;
    for (std::size_t u = 0; u < r && usable; ++u) usable = basis[u] != basis[r];
  }
  if (!usable) return Solve(b);
  iterations_ = 0;
  suggested_.clear();
  warm_ = false;
  basis_ = basis;
  Binv_ = inverse;
  SmallTimes(Binv_.data(), b.data(), m_, x_.data());
  pivots_since_refactor_ = 0;
  if (ResidualOk(b)) {  // else the inverse is not B's
    ComputeReducedCosts(false);
    bool dual_feasible = true;
    for (int j = 0; j < n_ && dual_feasible; ++j) dual_feasible = d_(j) >= -tol_.optimality;
    SimplexStatus status = SimplexStatus::kIterationLimit;
    if (dual_feasible) {
      status = DualPhase(b);
    } else if (x_.minCoeff() >= -tol_.feasibility) {
      status = PrimalIterate(false);
      if (status == SimplexStatus::kOptimal) {
        if (ResidualOk(b)) {
          Finish();
        } else {
          status = SimplexStatus::kIterationLimit;
        }
      }
    }
    if (status == SimplexStatus::kOptimal || status == SimplexStatus::kInfeasible) {
      ++suggestions_accepted_;
      return status;
    }
  }
  iterations_ = 0;
  return ColdSolve(b);
}

// Starts from suggested_: kIterationLimit asks the caller for a cold start.
SimplexStatus DenseSimplex::SuggestedSolve(const Eigen::VectorXd& b) {
  warm_ = false;
  if (static_cast<int>(suggested_.size()) != m_) return SimplexStatus::kIterationLimit;
  std::vector<bool> used(n_, false);
  for (const int j : suggested_) {
    if (j < 0 || j >= n_ || used[j]) return SimplexStatus::kIterationLimit;
    used[j] = true;
  }
  basis_ = suggested_;
  if (!Refactor(b)) return SimplexStatus::kIterationLimit;
  bool dual_feasible = true;
  for (int j = 0; j < n_ && dual_feasible; ++j) dual_feasible = d_(j) >= -tol_.optimality;
  if (dual_feasible) return DualPhase(b);
  for (int r = 0; r < m_; ++r) {
    if (x_(r) < -tol_.feasibility) return SimplexStatus::kIterationLimit;
  }
  const SimplexStatus status = PrimalIterate(false);
  if (status != SimplexStatus::kOptimal) return status;
  // Accept the primal result only if the refactored basis is still optimal.
  if (!Refactor(b)) return SimplexStatus::kIterationLimit;
  for (int r = 0; r < m_; ++r) {
    if (x_(r) < -tol_.feasibility) return SimplexStatus::kIterationLimit;
  }
  for (int j = 0; j < n_; ++j) {
    if (d_(j) < -tol_.optimality) return SimplexStatus::kIterationLimit;
  }
  if (!ResidualOk(b)) return SimplexStatus::kIterationLimit;
  Finish();
  return SimplexStatus::kOptimal;
}

// Dual simplex from a dual feasible basis with x_B = B^-1 b, until optimal with a small
// residual (refactoring once if the residual is too large).
SimplexStatus DenseSimplex::DualPhase(const Eigen::VectorXd& b) {
  for (int round = 0; round < 2; ++round) {
    const SimplexStatus status = DualIterate();
    if (status != SimplexStatus::kOptimal) return status;  // kInfeasible: basis stays warm
    if (ResidualOk(b)) {
      Finish();
      return SimplexStatus::kOptimal;
    }
    if (!Refactor(b)) return SimplexStatus::kIterationLimit;
    for (int j = 0; j < n_; ++j) {
      if (d_(j) < -tol_.optimality) return SimplexStatus::kIterationLimit;
    }
  }
  return SimplexStatus::kIterationLimit;
}

// After phase 1: pivot basic artificials (at zero level) out for structural columns.
bool DenseSimplex::DriveOutArtificials() {
  for (int r = 0; r < m_; ++r) {
    if (!IsArtificial(basis_[r])) continue;
    ComputeRow(r);
    int best = -1;
    for (int j = 0; j < n_; ++j) {
      if (std::abs(row_(j)) > tol_.pivot &&
          (best < 0 || std::abs(row_(j)) > std::abs(row_(best)))) {
        best = j;
      }
    }
    if (best < 0) return false;  // redundant row
    ComputeColumn(best);
    Pivot(r, best);
  }
  return true;
}

SimplexStatus DenseSimplex::ColdSolve(const Eigen::VectorXd& b) {
  warm_ = false;
  // Start from the artificial basis B = D = diag(sign b): x_B = |b| >= 0.
  for (int r = 0; r < m_; ++r) {
    art_sign_(r) = b(r) < 0.0 ? -1.0 : 1.0;
    basis_[r] = n_ + r;
  }
  Binv_ = art_sign_.asDiagonal();
  x_ = b.cwiseAbs();
  pivots_since_refactor_ = 0;
  // Phase 1: minimise the sum of artificials.
  ComputeReducedCosts(true);
  SimplexStatus status = PrimalIterate(true);
  if (status != SimplexStatus::kOptimal) return status;
  double infeasibility = 0.0;
  for (int r = 0; r < m_; ++r) {
    if (IsArtificial(basis_[r])) infeasibility += std::abs(x_(r));
  }
  const double scale = 1.0 + b.lpNorm<Eigen::Infinity>();
  if (infeasibility > tol_.feasibility * scale) return SimplexStatus::kInfeasible;
  const bool full_rank = DriveOutArtificials();
  // Phase 2 (basic artificials of redundant rows stay at zero: they never re-enter).
  ComputeReducedCosts(false);
  status = PrimalIterate(false);
  if (status != SimplexStatus::kOptimal) return status;
  const bool refactored = full_rank && Refactor(b);
  if (refactored) {
    // Clean up drift: more primal pivots if the refactored basis asks for them.
    bool primal_ok = true;
    for (int r = 0; r < m_; ++r) primal_ok = primal_ok && x_(r) >= -tol_.feasibility;
    if (primal_ok) status = PrimalIterate(false);
  }
  if (status == SimplexStatus::kOptimal) {
    Finish();
    warm_ = warm_ && refactored;
  }
  return status;
}

void DenseSimplex::Finish() {
  objective_ = 0.0;
  warm_ = true;
  for (int r = 0; r < m_; ++r) {
    const int j = basis_[r];
    if (IsArtificial(j)) {
      warm_ = false;
    } else {
      objective_ += c_(j) * std::max(0.0, x_(r));
    }
  }
}

}  // namespace internal
}  // namespace cograsp
