#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "cograsp/quality/quality.h"
#include "dense_simplex.h"
#include "qdistance_internal.h"

namespace cograsp {

namespace {

using internal::DenseSimplex;
using internal::SimplexStatus;

using Vertex = Eigen::Matrix<double, 6, 1>;

// Visiting order of the vertices @p candidates (indices into @p vertices): the longest
// first (it usually decides rho), then always the unvisited vertex closest in direction to
// the last one, so that each LP warm-starts from the optimal basis of a similar right-hand
// side.
// @p order receives the order; @p lengths and @p used are scratch (kept for their memory).
void WarmStartOrder(const std::vector<Vertex>& vertices, const std::vector<int>& candidates,
                    std::vector<int>* order_out, std::vector<double>* lengths_scratch,
                    std::vector<char>* used_scratch) {
  std::vector<int>& order = *order_out;
  order.clear();
  if (candidates.empty()) return;
  const std::size_t K = candidates.size();
  std::vector<double>& lengths = *lengths_scratch;
  lengths.resize(K);
  std::size_t current = 0;
  for (std::size_t k = 0; k < K; ++k) {
    lengths[k] = vertices[candidates[k]].norm();
    if (lengths[k] > lengths[current]) current = k;
  }
  std::vector<char>& used = *used_scratch;
  used.assign(K, 0);
  for (std::size_t step = 0; step < K; ++step) {
    order.push_back(candidates[current]);
    used[current] = 1;
    std::size_t next = K;
    double best = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < K; ++k) {
      if (used[k]) continue;
      const double cosine = vertices[candidates[k]].dot(vertices[candidates[current]]) /
                            std::max(1e-300, lengths[k] * lengths[current]);
      if (cosine > best) {
        best = cosine;
        next = k;
      }
    }
    if (next == K) break;
    current = next;
  }
}

}  // namespace

namespace internal {

// An optimal (hence dual feasible) basis of a vertex LP and its duals y = B^-T 1: for any
// right-hand side q, q^T y is a lower bound on gauge(q), the larger the closer the basis.
struct BasisEntry {
  std::vector<int> basis;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 8, 8> inverse;
  Vertex duals;
  bool from_hand = false;  // a basis of the shared hand alone (RhoPair)
};

// A basis of the bound LP over the column subset S (indices into S), its inverse and duals.
struct BoundBasis {
  int basis[6] = {0, 0, 0, 0, 0, 0};
  Eigen::Matrix<double, 6, 6> inverse;
  Vertex duals;
};

}  // namespace internal

namespace internal {

// A mean m of some exact vertices of one task, for bounds without an LP (RhoOfTasks).
struct DerivedMean {
  Vertex unit;    // m / |m|
  double length;  // |m|
  double gauge;   // mean of the gauges
  std::size_t task;
};

// The solver's memory: the wrench set of the last call, its simplex (warm), the gauges of
// the vertices solved for it, and the optimal basis of its first LP.
struct QDistanceState {
  WrenchMatrix wrenches;
  std::unique_ptr<DenseSimplex> simplex;
  std::vector<Vertex> solved;    // distinct vertices met for `wrenches`...
  std::vector<double> gauges;    // ...their gauges (exact) or upper bounds on them...
  std::vector<char> exact;       // ...and which of the two (1: exact gauge, 0: bound).
  bool not_closure = false;      // some vertex LP of `wrenches` was infeasible.
  std::vector<int> first_basis;  // optimal basis of the first LP of the last set.
  std::vector<BasisEntry> pool;  // optimal bases of the LPs solved for `wrenches`.
  // Upper bounds: the gauge LP over a subset S of the columns of `wrenches` (S: the columns
  // of the pool's bases when it was made, and the extreme wrench along each +-e_i).
  Eigen::Matrix<double, Eigen::Dynamic, 6> bound_columns;  // S^T (a row per column of S)
  bool bound_made = false;                                 // S made for `wrenches`...
  std::size_t bound_pool_size = 0;                         // ...from a pool of this size.
  std::vector<int> bound_index;        // column j of `wrenches` -> its index in S, or -1.
  std::vector<BoundBasis> bound_pool;  // optimal bases of the bound LPs (indices into S).
  Eigen::VectorXd bound_reduced;       // scratch of the bound LPs: reduced costs...
  Eigen::VectorXd bound_row;           // ...a row of B^-1 S and its ratios.
  Eigen::VectorXd bound_ratio;
  bool skip_by_bounds = true;  // false: every vertex LP is solved (for tests).
  long derived = 0;            // bounds that sufficed without an LP (sublinearity).
  bool has_set = false;        // `wrenches` and `simplex` hold a set (else both are memory).
  Eigen::VectorXd ones;        // the costs: 1 per wrench.
  // RhoPair: the shared hand, its own simplex, the vertices solved for it and their bases.
  WrenchMatrix hand;
  std::unique_ptr<DenseSimplex> hand_simplex;
  std::vector<Vertex> hand_solved;
  std::vector<BasisEntry> hand_pool;
  // Scratch of RhoOfTasks, kept for its memory only (every call overwrites it).
  struct Scratch {
    std::vector<std::vector<int>> members;
    std::vector<char> leading, needed, member_of, done, used;
    std::vector<int> candidates, order, exact, sources;
    std::vector<double> beats, largest, projections, lengths;
    std::vector<DerivedMean> means;
  } scratch;
  long pivots_before = 0;    // pivots of the simplex objects already discarded...
  long accepted_before = 0;  // ...and their accepted suggested bases.
  QDistanceSolver::Stats stats;
};

}  // namespace internal

namespace {

using internal::BasisEntry;
using internal::BoundBasis;
using internal::QDistanceState;

// Bases kept per wrench set: one per distinct vertex of the standard tasks and more.
constexpr std::size_t kPoolSize = 64;

// Before the LP for q: among the current warm basis, the optimal bases of the LPs solved
// for this wrench set (`pool`) and the dual feasible `extra` ones, start from the one with
// the largest lower bound q^T y, the nearest to q's optimum.
const BasisEntry* ChooseStart(const Vertex& q, const std::vector<BasisEntry>& pool,
                              const std::vector<const BasisEntry*>& extra, DenseSimplex* simplex) {
  double best_value = -std::numeric_limits<double>::infinity();
  if (simplex->has_basis()) best_value = q.dot(simplex->duals().head<6>());
  const BasisEntry* best = nullptr;
  auto consider = [&](const BasisEntry& entry) {
    const double value = q.dot(entry.duals);
    if (value > best_value + 1e-12 * (1.0 + std::abs(value))) {
      best_value = value;
      best = &entry;
    }
  };
  for (const BasisEntry& entry : pool) consider(entry);
  for (const BasisEntry* entry : extra) consider(*entry);
  if (best != nullptr && simplex->TryWarmBasis(best->basis, best->inverse)) return best;
  return nullptr;
}

// Vertices at least this fraction of the longest vertex of their task are solved first
// and always exactly; the shorter ones (the background vertices of a standard task) are
// solved only if an upper bound on their gauge cannot show that they do not decide rho.
constexpr double kLeadingFraction = 0.5;
// A vertex is skipped when its upper bound is below the largest exact gauge of each of its
// tasks by at least this relative margin (so LP rounding cannot change rho).
constexpr double kBoundMargin = 1e-6;
// A bound LP is tried only if the lower bound q^T y of the kept bases is below this
// fraction of the gauge to beat (else the vertex is likely to matter: it is solved).
constexpr double kTryBoundBelow = 0.5;

// Marks, for each i, the wrenches with the largest and the smallest i-th coordinate.
void MarkAxisExtremes(const WrenchMatrix& wrenches, std::vector<char>* marks) {
  if (wrenches.cols() == 0) return;
  Eigen::Index top[6] = {0, 0, 0, 0, 0, 0};
  Eigen::Index bottom[6] = {0, 0, 0, 0, 0, 0};
  Vertex high = wrenches.col(0);
  Vertex low = high;
  for (Eigen::Index j = 1; j < wrenches.cols(); ++j) {
    for (int i = 0; i < 6; ++i) {
      const double value = wrenches(i, j);
      if (value > high(i)) {
        high(i) = value;
        top[i] = j;
      }
      if (value < low(i)) {
        low(i) = value;
        bottom[i] = j;
      }
    }
  }
  for (int i = 0; i < 6; ++i) {
    (*marks)[top[i]] = 1;
    (*marks)[bottom[i]] = 1;
  }
}

// Makes S = the columns of the pool's bases and, for each i, the wrenches with the largest
// and the smallest i-th coordinate; forgets the bases of S made before.
void MakeBoundSubset(const WrenchMatrix& wrenches, QDistanceState* state) {
  std::vector<char> in_subset(wrenches.cols(), 0);
  for (const BasisEntry& entry : state->pool) {
    for (const int j : entry.basis) in_subset[j] = 1;
  }
  MarkAxisExtremes(wrenches, &in_subset);
  state->bound_index.assign(wrenches.cols(), -1);
  int count = 0;
  for (Eigen::Index j = 0; j < wrenches.cols(); ++j) {
    if (in_subset[j]) state->bound_index[j] = count++;
  }
  state->bound_columns.resize(count, 6);
  for (Eigen::Index j = 0; j < wrenches.cols(); ++j) {
    if (state->bound_index[j] >= 0) {
      state->bound_columns.row(state->bound_index[j]) = wrenches.col(j).transpose();
    }
  }
  state->bound_ratio.resize(count);
  state->bound_pool.clear();
  state->bound_pool.reserve(kPoolSize);
  state->bound_pool_size = state->pool.size();
  state->bound_made = true;
}

// gauge over the columns S of @p columns: min 1^T x s.t. S x = q, x >= 0, by the dual
// simplex from the dual feasible basis @p basis (indices into S, with its inverse), which
// becomes the optimal one. +inf if q is outside the cone of S, or if the solve does not
// end cleanly (at most kMaxPivots pivots, a small residual): the caller then solves the
// vertex's own LP, so a failure here costs time, never a wrong value.
double BoundDualSimplex(const Eigen::Matrix<double, Eigen::Dynamic, 6>& columns_t, const Vertex& q,
                        BoundBasis* basis, Eigen::VectorXd* reduced, Eigen::VectorXd* row,
                        Eigen::VectorXd* ratio, long* pivots) {
  constexpr int kMaxPivots = 60;
  constexpr double kTol = 1e-9;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const Eigen::Index n = columns_t.rows();
  Eigen::Matrix<double, 6, 6>& inverse = basis->inverse;
  Vertex x = inverse * q;
  const Vertex y = inverse.transpose() * Vertex::Ones();
  reduced->resize(n);
  row->resize(n);
  internal::TransposeTimes6(columns_t.data(), y.data(), static_cast<int>(n), reduced->data());
  reduced->array() = 1.0 - reduced->array();
  for (int iteration = 0;; ++iteration) {
    // Leaving: the most infeasible row, scaled by the norm of its row of B^-1.
    int leave = -1;
    double best_score = 0.0;
    for (int r = 0; r < 6; ++r) {
      if (x(r) >= -kTol) continue;
      double row_norm = 0.0;  // only for the infeasible rows
      for (int c = 0; c < 6; ++c) row_norm += inverse(r, c) * inverse(r, c);
      const double score = x(r) * x(r) / (1e-12 + row_norm);
      if (score > best_score) {
        best_score = score;
        leave = r;
      }
    }
    if (leave < 0) break;
    if (iteration == kMaxPivots) return kInf;
    const Vertex inverse_row = inverse.row(leave).transpose();
    internal::TransposeTimes6(columns_t.data(), inverse_row.data(), static_cast<int>(n),
                              row->data());
    const int size = static_cast<int>(n);
    const double least =
        internal::DualRatios(row->data(), reduced->data(), size, kTol, ratio->data());
    if (!(least < kInf)) return kInf;  // q outside the cone of S
    const int enter = internal::DualEnter(ratio->data(), row->data(), size, least + 1e-12, false);
    const Vertex column = inverse * columns_t.row(enter).transpose();
    const double pivot = column(leave);
    if (std::abs(pivot) < kTol) return kInf;
    *reduced -= ((*reduced)(enter) / (*row)(enter)) * *row;
    (*reduced)(enter) = 0.0;
    const double step = x(leave) / pivot;
    x -= step * column;
    x(leave) = step;
    for (int c = 0; c < 6; ++c) {  // column by column: contiguous
      const double scaled = inverse(leave, c) / pivot;
      inverse.col(c) -= column * scaled;
      inverse(leave, c) = scaled;
    }
    basis->basis[leave] = enter;
    ++*pivots;
  }
  Vertex residual = q;
  double objective = 0.0;
  for (int r = 0; r < 6; ++r) {
    residual -= columns_t.row(basis->basis[r]).transpose() * x(r);
    objective += std::max(0.0, x(r));
  }
  if (residual.lpNorm<Eigen::Infinity>() > 1e-10 * (1.0 + q.lpNorm<Eigen::Infinity>())) {
    return kInf;
  }
  basis->duals = inverse.transpose() * Vertex::Ones();
  return objective;
}

// An upper bound on gauge_{co W}(q): the gauge over the subset S (fewer columns, so a larger
// or equal minimum); +inf if q is outside the cone of S. A finite bound also shows that q
// is inside the cone of W.
double GaugeUpperBound(const WrenchMatrix& wrenches, const Vertex& q, QDistanceState* state) {
  if (!state->bound_made || state->bound_pool_size != state->pool.size()) {
    MakeBoundSubset(wrenches, state);
  }
  ++state->stats.bound_lps;
  // Start from the dual feasible basis with the largest lower bound q^T y: one of the earlier
  // bound LPs, or one of the pool (its columns are all in S, and a basis dual feasible for W
  // is dual feasible for the fewer columns of S).
  double best_value = -std::numeric_limits<double>::infinity();
  const BoundBasis* best_bound = nullptr;
  const BasisEntry* best_pool = nullptr;
  for (const BoundBasis& entry : state->bound_pool) {
    const double value = q.dot(entry.duals);
    if (value > best_value) {
      best_value = value;
      best_bound = &entry;
    }
  }
  for (const BasisEntry& entry : state->pool) {
    const double value = q.dot(entry.duals);
    if (value > best_value + 1e-12 * (1.0 + std::abs(value))) {
      best_value = value;
      best_pool = &entry;
    }
  }
  BoundBasis start;
  if (best_pool != nullptr) {
    if (best_pool->basis.size() != 6 || best_pool->inverse.rows() != 6) {
      return std::numeric_limits<double>::infinity();
    }
    for (int r = 0; r < 6; ++r) start.basis[r] = state->bound_index[best_pool->basis[r]];
    start.inverse = best_pool->inverse;
  } else if (best_bound != nullptr) {
    start = *best_bound;
  } else {
    return std::numeric_limits<double>::infinity();
  }
  long pivots = 0;
  const double bound = BoundDualSimplex(state->bound_columns, q, &start, &state->bound_reduced,
                                        &state->bound_row, &state->bound_ratio, &pivots);
  state->pivots_before += pivots;
  if (bound < std::numeric_limits<double>::infinity() && state->bound_pool.size() < kPoolSize) {
    state->bound_pool.push_back(start);
  }
  return bound;
}

// The largest lower bound q^T y on gauge(q) from the duals y of the kept optimal bases (each
// dual feasible for every right-hand side: W^T y <= 1).
double GaugeLowerBound(const Vertex& q, const QDistanceState& state) {
  double bound = 0.0;
  for (const BasisEntry& entry : state.pool) bound = std::max(bound, q.dot(entry.duals));
  return bound;
}

// t_k = max{t : t q_k in co(W)} = 1 / gauge_{co W}(q_k) when 0 is inside co(W), and
// gauge(q) = min{1^T lambda : W lambda = q, lambda >= 0}; rho = 1 / max_k gauge(q_k). All
// these LPs share W and the costs, so each one warm-starts (dual simplex) from the previous
// optimal basis. Some q_k outside the cone of W (LP infeasible) means 0 is not inside co(W):
// rho = 0 for every task. Distinct vertices are solved once across tasks (the background
// vertices are shared), and once across calls on the same wrench set (they stay in @p state).
//
// Only the largest gauge of each task matters. The long vertices of each task are solved
// first; then a shorter vertex whose gauge has an upper bound (GaugeUpperBound) below the
// largest exact gauge of each of its tasks cannot change rho and needs no LP. The bound is
// finite only if the vertex is inside the cone of W, so closure is still decided exactly:
// every vertex is either solved (an infeasible LP gives rho = 0) or shown inside the cone.
std::vector<double> RhoOfTasks(const WrenchMatrix& wrenches,
                               const std::vector<const WrenchMatrix*>& task_vertices,
                               QDistanceState* state,
                               const std::vector<const BasisEntry*>& extra = {}) {
  std::vector<double> rho(task_vertices.size(), 0.0);
  if (wrenches.cols() < 7) return rho;
  const bool same_set = state->has_set && state->simplex != nullptr &&
                        state->wrenches.cols() == wrenches.cols() && state->wrenches == wrenches;
  if (!same_set) {
    state->ones.setOnes(wrenches.cols());
    if (state->simplex != nullptr) {
      if (state->has_set) {
        state->pivots_before += state->simplex->pivots();
        state->accepted_before += state->simplex->suggestions_accepted();
      }
      state->simplex->Reset(wrenches, state->ones);
    } else {
      state->simplex = std::make_unique<DenseSimplex>(wrenches, state->ones);
    }
    state->has_set = true;
    state->wrenches = wrenches;
    state->solved.clear();
    state->gauges.clear();
    state->exact.clear();
    state->pool.clear();
    state->bound_made = false;
    state->not_closure = false;
  }
  if (state->not_closure) return rho;
  // Distinct nonzero vertices, indices into state->solved; the new ones are appended.
  QDistanceState::Scratch& scratch = state->scratch;
  std::vector<std::vector<int>>& members = scratch.members;
  if (members.size() < task_vertices.size()) members.resize(task_vertices.size());
  for (std::size_t t = 0; t < task_vertices.size(); ++t) members[t].clear();
  const std::size_t first_new = state->solved.size();
  for (std::size_t t = 0; t < task_vertices.size(); ++t) {
    const WrenchMatrix& vertices = *task_vertices[t];
    for (Eigen::Index k = 0; k < vertices.cols(); ++k) {
      if (vertices.col(k).isZero(0.0)) continue;
      int index = -1;
      for (std::size_t u = 0; u < state->solved.size() && index < 0; ++u) {
        if (state->solved[u] == vertices.col(k)) index = static_cast<int>(u);
      }
      if (index < 0) {
        index = static_cast<int>(state->solved.size());
        state->solved.push_back(vertices.col(k));
      } else if (static_cast<std::size_t>(index) < first_new) {
        ++state->stats.cached;
      }
      if (std::find(members[t].begin(), members[t].end(), index) == members[t].end()) {
        members[t].push_back(index);
      }
    }
  }
  if (state->solved.empty()) return rho;
  const std::size_t total = state->solved.size();
  state->gauges.resize(total, std::numeric_limits<double>::infinity());
  state->exact.resize(total, 0);
  // Leading vertices: not exact yet and at least kLeadingFraction of the longest vertex of
  // one of their tasks (every vertex not exact yet, when skipping is off).
  std::vector<char>& leading = scratch.leading;
  leading.assign(total, 0);
  std::vector<char>& needed = scratch.needed;  // some task of this call has it, not exact yet.
  needed.assign(total, 0);
  for (std::size_t t = 0; t < task_vertices.size(); ++t) {
    double longest = 0.0;
    for (const int u : members[t]) longest = std::max(longest, state->solved[u].norm());
    for (const int u : members[t]) {
      if (state->exact[u]) continue;
      needed[u] = 1;
      if (!state->skip_by_bounds || state->solved[u].norm() >= kLeadingFraction * longest) {
        leading[u] = 1;
      }
    }
  }
  bool first_lp = first_new == 0;
  const bool suggest = first_lp && !same_set && !state->first_basis.empty() && extra.empty();
  if (suggest) {
    state->simplex->SuggestBasis(state->first_basis);
    ++state->stats.suggested_bases;
  }
  // Solves vertex u's LP exactly; false if it is infeasible (not closure).
  auto solve = [&](int u) {
    ++state->stats.lps;
    const Vertex& q = state->solved[u];
    if (!(first_lp && suggest)) {
      const BasisEntry* start = ChooseStart(q, state->pool, extra, state->simplex.get());
      if (start != nullptr && start->from_hand) ++state->stats.hand_starts;
    }
    if (state->simplex->Solve(q) != SimplexStatus::kOptimal) {
      state->not_closure = true;
      return false;
    }
    state->gauges[u] = state->simplex->objective();
    state->exact[u] = 1;
    if (state->simplex->has_basis()) {
      if (first_lp) state->first_basis = state->simplex->basis();
      if (state->pool.size() < kPoolSize) {
        state->pool.push_back({state->simplex->basis(), state->simplex->basis_inverse(),
                               state->simplex->duals().head<6>(), false});
      }
    }
    first_lp = false;
    return true;
  };
  std::vector<int>& candidates = scratch.candidates;
  candidates.clear();
  for (std::size_t u = 0; u < total; ++u) {
    if (leading[u]) candidates.push_back(static_cast<int>(u));
  }
  std::vector<int>& order = scratch.order;
  WarmStartOrder(state->solved, candidates, &order, &scratch.lengths, &scratch.used);
  for (const int u : order) {
    if (!solve(u)) return rho;
  }
  // The other vertices: the largest exact gauge of each task so far is the one to beat.
  candidates.clear();
  for (std::size_t u = 0; u < total; ++u) {
    if (needed[u] && !leading[u]) candidates.push_back(static_cast<int>(u));
  }
  const std::size_t num_tasks = task_vertices.size();
  std::vector<char>& member_of = scratch.member_of;  // [t * total + u]: task t has vertex u
  member_of.assign(num_tasks * total, 0);
  for (std::size_t t = 0; t < num_tasks; ++t) {
    for (const int v : members[t]) member_of[t * total + v] = 1;
  }
  auto in_task = [&](std::size_t t, int u) { return member_of[t * total + u] != 0; };
  WarmStartOrder(state->solved, candidates, &order, &scratch.lengths, &scratch.used);
  std::vector<char>& done = scratch.done;
  done.assign(order.size(), 0);
  // The gauge to beat of each candidate: the least over its tasks of their largest exact
  // gauge (it changes only when a vertex is solved exactly).
  std::vector<double>& beats = scratch.beats;
  beats.resize(order.size());
  std::vector<double>& largest = scratch.largest;
  largest.resize(num_tasks);
  auto update_beats = [&]() {
    for (std::size_t t = 0; t < num_tasks; ++t) {
      largest[t] = 0.0;
      for (const int v : members[t]) {
        if (state->exact[v]) largest[t] = std::max(largest[t], state->gauges[v]);
      }
    }
    for (std::size_t i = 0; i < order.size(); ++i) {
      double least = std::numeric_limits<double>::infinity();
      for (std::size_t t = 0; t < num_tasks; ++t) {
        if (in_task(t, order[i])) least = std::min(least, largest[t]);
      }
      beats[i] = least / (1.0 + kBoundMargin);
    }
  };
  update_beats();
  // gauge is sublinear and positively homogeneous: q = t m + r with t > 0, m the mean of some
  // vertices v_k and r a vertex (or 0) gives gauge(q) <= t mean_k gauge(v_k) + gauge(r). With
  // m the mean of a task's exact vertices, or of two of them, and r a vertex with a known
  // bound, this bounds a vertex without an LP (for the standard tasks: the background vertex
  // along their force, then the ones along their torque axes from the opposite force one).
  using Mean = internal::DerivedMean;
  std::vector<Mean>& means = scratch.means;
  means.clear();
  if (state->skip_by_bounds && !order.empty()) {
    std::vector<int>& exact = scratch.exact;
    for (std::size_t t = 0; t < num_tasks; ++t) {
      exact.clear();
      for (const int v : members[t]) {
        if (state->exact[v]) exact.push_back(v);
      }
      auto add = [&](const Vertex& sum, double gauge_sum, int count) {
        const double length = sum.norm() / count;
        if (length > 0.0) means.push_back({sum / (count * length), length, gauge_sum / count, t});
      };
      if (exact.size() >= 2) {
        Vertex sum = Vertex::Zero();
        double gauge_sum = 0.0;
        for (const int v : exact) {
          sum += state->solved[v];
          gauge_sum += state->gauges[v];
        }
        add(sum, gauge_sum, static_cast<int>(exact.size()));
      }
      if (exact.size() >= 3 && exact.size() <= 8) {
        for (std::size_t a = 0; a < exact.size(); ++a) {
          for (std::size_t b = a + 1; b < exact.size(); ++b) {
            add(state->solved[exact[a]] + state->solved[exact[b]],
                state->gauges[exact[a]] + state->gauges[exact[b]], 2);
          }
        }
      }
    }
  }
  // projections[i * M + k] = q_{order[i]}^T unit_k (M means), for a quick parallelism test.
  const std::size_t num_means = means.size();
  std::vector<double>& projections = scratch.projections;
  projections.resize(order.size() * num_means);
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (std::size_t k = 0; k < num_means; ++k) {
      projections[i * num_means + k] = state->solved[order[i]].dot(means[k].unit);
    }
  }
  // The bound on gauge(q) for candidate i from q - r = t m, r candidate j (or 0 if j < 0).
  auto derived_bound = [&](std::size_t i, int j) {
    double bound = std::numeric_limits<double>::infinity();
    const int u = order[i];
    const int r = j < 0 ? -1 : order[j];
    const double rest = j < 0 ? 0.0 : state->gauges[r];
    if (!std::isfinite(rest)) return bound;
    const Vertex& q = state->solved[u];
    const Vertex d = r < 0 ? q : Vertex(q - state->solved[r]);
    const double d2 = d.squaredNorm();
    for (std::size_t k = 0; k < num_means; ++k) {
      const double along =
          projections[i * num_means + k] - (j < 0 ? 0.0 : projections[j * num_means + k]);
      if (!(along > 0.0) || along * along < (1.0 - 1e-9) * d2) continue;  // not parallel
      const Mean& mean = means[k];
      if (!in_task(mean.task, u) || (r >= 0 && !in_task(mean.task, r))) continue;
      if ((d - along * mean.unit).squaredNorm() > 1e-24 * d2) continue;
      bound = std::min(bound, (along / mean.length) * mean.gauge + rest);
    }
    return bound * (1.0 + kBoundMargin);
  };
  // Marks the remaining candidates whose derived bound (from candidate j's bound, or from 0
  // if j < 0) suffices as skipped, and derives from those in turn.
  auto skip_derived = [&](int first) {
    if (means.empty()) return;
    std::vector<int>& sources = scratch.sources;
    sources.assign(1, first);
    while (!sources.empty()) {
      const int j = sources.back();
      sources.pop_back();
      for (std::size_t i = 0; i < order.size(); ++i) {
        if (done[i] || static_cast<int>(i) == j || !(beats[i] > 0.0)) continue;
        const int u = order[i];
        state->gauges[u] = std::min(state->gauges[u], derived_bound(i, j));
        if (state->gauges[u] <= beats[i]) {
          done[i] = 1;
          ++state->stats.skipped;
          ++state->derived;
          sources.push_back(static_cast<int>(i));
        }
      }
    }
  };
  skip_derived(-1);
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (done[i]) continue;
    done[i] = 1;
    const int u = order[i];
    const double beat = beats[i];
    const Vertex& q = state->solved[u];
    bool skip = false;
    if (beat > 0.0) {
      if (state->gauges[u] <= beat) {
        skip = true;  // its bound from an earlier call suffices
      } else if (GaugeLowerBound(q, *state) < kTryBoundBelow * beat) {
        const double bound = GaugeUpperBound(wrenches, q, state);
        state->gauges[u] = std::min(state->gauges[u], bound);
        skip = bound <= beat;
      }
    }
    if (skip) {
      ++state->stats.skipped;
      skip_derived(static_cast<int>(i));
      continue;
    }
    if (!solve(u)) return rho;
    update_beats();
    skip_derived(static_cast<int>(i));
  }
  // rho below the closure tolerance (relative to the wrench scale) is no closure.
  const double scale = std::sqrt(wrenches.colwise().squaredNorm().maxCoeff());
  for (std::size_t t = 0; t < task_vertices.size(); ++t) {
    double max_gauge = 0.0;
    double max_length = 0.0;
    for (const int u : members[t]) {
      if (state->exact[u]) max_gauge = std::max(max_gauge, state->gauges[u]);
      max_length = std::max(max_length, state->solved[u].norm());
    }
    if (!(max_gauge > 0.0)) continue;
    const double value = 1.0 / max_gauge;
    if (value * max_length > kClosureTolerance * scale) rho[t] = value;
  }
  return rho;
}

// The optimal bases of the shared hand's own vertex LPs (solved once per vertex and shared
// hand), and of them those dual feasible for the pair: no wrench of `other` beyond the facet.
std::vector<const BasisEntry*> HandStarts(const WrenchMatrix& shared, const WrenchMatrix& other,
                                          const std::vector<const WrenchMatrix*>& task_vertices,
                                          QDistanceState* state) {
  std::vector<const BasisEntry*> starts;
  if (shared.cols() < 6) return starts;
  const bool same_hand = state->hand_simplex != nullptr && state->hand.cols() == shared.cols() &&
                         state->hand == shared;
  if (!same_hand) {
    state->hand = shared;
    state->hand_simplex =
        std::make_unique<DenseSimplex>(shared, Eigen::VectorXd::Ones(shared.cols()));
    state->hand_solved.clear();
    state->hand_pool.clear();
  }
  for (const WrenchMatrix* vertices : task_vertices) {
    for (Eigen::Index k = 0; k < vertices->cols(); ++k) {
      const Vertex q = vertices->col(k);
      if (q.isZero(0.0)) continue;
      if (std::find(state->hand_solved.begin(), state->hand_solved.end(), q) !=
          state->hand_solved.end()) {
        continue;
      }
      state->hand_solved.push_back(q);
      ChooseStart(q, state->hand_pool, {}, state->hand_simplex.get());
      if (state->hand_simplex->Solve(q) == SimplexStatus::kOptimal &&
          state->hand_simplex->has_basis() && state->hand_pool.size() < kPoolSize) {
        state->hand_pool.push_back({state->hand_simplex->basis(),
                                    state->hand_simplex->basis_inverse(),
                                    state->hand_simplex->duals().head<6>(), true});
      }
    }
  }
  const double tol = 1e-9;
  for (const BasisEntry& entry : state->hand_pool) {
    bool feasible = true;
    for (Eigen::Index j = 0; j < other.cols() && feasible; ++j) {
      feasible = other.col(j).dot(entry.duals) <= 1.0 + tol;
    }
    if (feasible) starts.push_back(&entry);
  }
  return starts;
}

std::vector<const WrenchMatrix*> VerticesOf(const std::vector<Task>& tasks) {
  std::vector<const WrenchMatrix*> vertices;
  for (const Task& task : tasks) vertices.push_back(&task.vertices);
  return vertices;
}

}  // namespace

// The state of a stateless call: each thread's own, forgotten before each call (no result
// carries over), its memory kept.
QDistanceState& FreshScratchState() {
  thread_local QDistanceState state;
  state.has_set = false;  // the next call starts a new set (RhoOfTasks clears its results)
  state.first_basis.clear();
  state.stats = QDistanceSolver::Stats();
  state.pivots_before = 0;
  state.accepted_before = 0;
  state.derived = 0;
  return state;
}

double TaskRhoLp(const WrenchMatrix& wrenches, const Task& task) {
  return RhoOfTasks(wrenches, {&task.vertices}, &FreshScratchState())[0];
}

std::vector<double> TaskRhoLp(const WrenchMatrix& wrenches, const std::vector<Task>& tasks) {
  return RhoOfTasks(wrenches, VerticesOf(tasks), &FreshScratchState());
}

QDistanceSolver::QDistanceSolver() : state_(std::make_unique<QDistanceState>()) {}
QDistanceSolver::~QDistanceSolver() = default;
QDistanceSolver::QDistanceSolver(QDistanceSolver&&) noexcept = default;
QDistanceSolver& QDistanceSolver::operator=(QDistanceSolver&&) noexcept = default;

// A moved-from solver gets a fresh state on its next use.
double QDistanceSolver::Rho(const WrenchMatrix& wrenches, const Task& task) {
  if (state_ == nullptr) Reset();
  return RhoOfTasks(wrenches, {&task.vertices}, state_.get())[0];
}

std::vector<double> QDistanceSolver::Rho(const WrenchMatrix& wrenches,
                                         const std::vector<Task>& tasks) {
  if (state_ == nullptr) Reset();
  return RhoOfTasks(wrenches, VerticesOf(tasks), state_.get());
}

double QDistanceSolver::RhoPair(const WrenchMatrix& shared, const WrenchMatrix& other,
                                const Task& task) {
  if (state_ == nullptr) Reset();
  const std::vector<const WrenchMatrix*> vertices = {&task.vertices};
  const std::vector<const BasisEntry*> starts = HandStarts(shared, other, vertices, state_.get());
  return RhoOfTasks(UniteWrenches(shared, other), vertices, state_.get(), starts)[0];
}

std::vector<double> QDistanceSolver::RhoPair(const WrenchMatrix& shared, const WrenchMatrix& other,
                                             const std::vector<Task>& tasks) {
  if (state_ == nullptr) Reset();
  const std::vector<const WrenchMatrix*> vertices = VerticesOf(tasks);
  const std::vector<const BasisEntry*> starts = HandStarts(shared, other, vertices, state_.get());
  return RhoOfTasks(UniteWrenches(shared, other), vertices, state_.get(), starts);
}

namespace internal {

std::vector<double> TaskRhoAllVertices(const WrenchMatrix& wrenches,
                                       const std::vector<Task>& tasks) {
  QDistanceState state;
  state.skip_by_bounds = false;
  return RhoOfTasks(wrenches, VerticesOf(tasks), &state);
}

VertexGauges TaskVertexGauges(const WrenchMatrix& wrenches, const std::vector<Task>& tasks) {
  QDistanceState state;
  RhoOfTasks(wrenches, VerticesOf(tasks), &state);
  VertexGauges result;
  result.vertices = state.solved;
  result.gauges = state.gauges;
  result.exact = state.exact;
  result.derived = state.derived;
  result.bound_lps = state.stats.bound_lps;
  return result;
}

}  // namespace internal

TaskQuality QDistanceSolver::Evaluate(const WrenchMatrix& wrenches, const Task& task) {
  TaskQuality quality;
  quality.rho = Rho(wrenches, task);
  quality.signed_quality = quality.rho > 0.0 ? quality.rho : -TaskDistancePlus(wrenches, task);
  return quality;
}

void QDistanceSolver::Reset() { state_ = std::make_unique<QDistanceState>(); }

QDistanceSolver::Stats QDistanceSolver::stats() const {
  if (state_ == nullptr) return Stats();
  Stats stats = state_->stats;
  const DenseSimplex* simplex = state_->simplex.get();
  stats.pivots = state_->pivots_before + (simplex != nullptr ? simplex->pivots() : 0);
  stats.accepted_bases =
      state_->accepted_before + (simplex != nullptr ? simplex->suggestions_accepted() : 0);
  return stats;
}

std::vector<VertexGauge> SolveVertexGauges(const WrenchMatrix& wrenches,
                                           const WrenchMatrix& vertices,
                                           const std::vector<VertexGauge>& starts) {
  std::vector<VertexGauge> out(static_cast<std::size_t>(vertices.cols()));
  if (wrenches.cols() < 6) return out;
  // Each thread's solver, kept for its memory only (Reset forgets the previous set).
  thread_local std::unique_ptr<DenseSimplex> simplex;
  thread_local Eigen::VectorXd ones;
  ones.setOnes(wrenches.cols());
  if (simplex == nullptr) {
    simplex = std::make_unique<DenseSimplex>(wrenches, ones);
  } else {
    simplex->Reset(wrenches, ones);
  }
  std::vector<int> start(6);
  for (Eigen::Index k = 0; k < vertices.cols(); ++k) {
    const std::size_t v = static_cast<std::size_t>(k);
    const Eigen::VectorXd q = vertices.col(k);
    SimplexStatus status;
    if (v < starts.size() && starts[v].optimal) {
      start.assign(starts[v].basis.begin(), starts[v].basis.end());
      status = simplex->SolveFrom(start, starts[v].inverse, q);
    } else {
      status = simplex->Solve(q);
    }
    if (status != SimplexStatus::kOptimal || !simplex->has_basis()) continue;
    VertexGauge& g = out[v];
    g.optimal = true;
    g.gauge = simplex->objective();
    std::copy(simplex->basis().begin(), simplex->basis().end(), g.basis.begin());
    g.duals = simplex->duals().head<6>();
    g.inverse = simplex->basis_inverse();
  }
  return out;
}

// min 1^T mu s.t. W lambda - Q mu = 0, 1^T lambda = 1, lambda, mu >= 0 (DESIGN §4.3).
double TaskDistancePlus(const WrenchMatrix& wrenches, const Task& task) {
  const Eigen::Index n = wrenches.cols();
  const Eigen::Index K = task.vertices.cols();
  if (n == 0) return std::numeric_limits<double>::infinity();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(7, n + K);
  A.topLeftCorner(6, n) = wrenches;
  A.topRightCorner(6, K) = -task.vertices;
  A.row(6).head(n).setOnes();
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n + K);
  c.tail(K).setOnes();
  Eigen::VectorXd b = Eigen::VectorXd::Zero(7);
  b(6) = 1.0;
  DenseSimplex simplex(A, c);
  if (simplex.Solve(b) != SimplexStatus::kOptimal) {
    return std::numeric_limits<double>::infinity();  // cannot happen when 0 is in int(Q)
  }
  return std::max(0.0, simplex.objective());
}

TaskQuality EvaluateTask(const WrenchMatrix& wrenches, const Task& task) {
  TaskQuality quality;
  quality.rho = TaskRhoLp(wrenches, task);
  quality.signed_quality = quality.rho > 0.0 ? quality.rho : -TaskDistancePlus(wrenches, task);
  return quality;
}

double TaskRhoFromHull(const HullFacets& hull, const Task& task) {
  if (!hull.full_dimensional || hull.offsets.size() == 0) return 0.0;
  if (hull.offsets.minCoeff() <= 0.0) return 0.0;
  // For each facet j: b_j / max_k n_j^T q_k.
  const Eigen::MatrixXd projections = hull.normals.transpose() * task.vertices;
  double rho = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < hull.offsets.size(); ++j) {
    const double reach = projections.row(j).maxCoeff();
    if (reach > 0.0) rho = std::min(rho, hull.offsets(j) / reach);
  }
  return std::isfinite(rho) ? rho : 0.0;
}

}  // namespace cograsp
