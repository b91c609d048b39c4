#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "cograsp/quality/quality.h"
#include "dense_simplex.h"

namespace cograsp {

namespace {

using internal::DenseSimplex;
using internal::SimplexStatus;

// Visiting order of the vertices: the longest first (it usually decides rho), then
// always the unvisited vertex closest in direction to the last one, so that each LP
// warm-starts from the optimal basis of a similar right-hand side.
std::vector<Eigen::Index> WarmStartOrder(const WrenchMatrix& vertices) {
  const Eigen::Index K = vertices.cols();
  std::vector<Eigen::Index> order;
  if (K == 0) return order;
  const Eigen::VectorXd lengths = vertices.colwise().norm();
  std::vector<bool> used(K, false);
  Eigen::Index current = 0;
  lengths.maxCoeff(&current);
  for (Eigen::Index step = 0; step < K; ++step) {
    order.push_back(current);
    used[current] = true;
    Eigen::Index next = -1;
    double best = -std::numeric_limits<double>::infinity();
    for (Eigen::Index k = 0; k < K; ++k) {
      if (used[k]) continue;
      const double cosine = vertices.col(k).dot(vertices.col(current)) /
                            std::max(1e-300, lengths(k) * lengths(current));
      if (cosine > best) {
        best = cosine;
        next = k;
      }
    }
    if (next < 0) break;
    current = next;
  }
  return order;
}

using Vertex = Eigen::Matrix<double, 6, 1>;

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

}  // namespace internal

namespace internal {

// The solver's memory: the wrench set of the last call, its simplex (warm), the gauges of
// the vertices solved for it, and the optimal basis of its first LP.
struct QDistanceState {
  WrenchMatrix wrenches;
  std::unique_ptr<DenseSimplex> simplex;
  std::vector<Vertex> solved;    // distinct vertices solved for `wrenches`...
  std::vector<double> gauges;    // ...and their gauges.
  bool not_closure = false;      // some vertex LP of `wrenches` was infeasible.
  std::vector<int> first_basis;  // optimal basis of the first LP of the last set.
  std::vector<BasisEntry> pool;  // optimal bases of the LPs solved for `wrenches`.
  // RhoPair: the shared hand, its own simplex, the vertices solved for it and their bases.
  WrenchMatrix hand;
  std::unique_ptr<DenseSimplex> hand_simplex;
  std::vector<Vertex> hand_solved;
  std::vector<BasisEntry> hand_pool;
  long pivots_before = 0;    // pivots of the simplex objects already discarded...
  long accepted_before = 0;  // ...and their accepted suggested bases.
  QDistanceSolver::Stats stats;
};

}  // namespace internal

namespace {

using internal::BasisEntry;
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

// t_k = max{t : t q_k in co(W)} = 1 / gauge_{co W}(q_k) when 0 is inside co(W), and
// gauge(q) = min{1^T lambda : W lambda = q, lambda >= 0}. All these LPs share W and the
// costs, so each one warm-starts (dual simplex) from the previous optimal basis. Some q_k
// outside the cone of W (LP infeasible) means 0 is not inside co(W): rho = 0 for every task.
// Distinct vertices are solved once across tasks (the background vertices are shared), and
// once across calls on the same wrench set (they stay in @p state).
std::vector<double> RhoOfTasks(const WrenchMatrix& wrenches,
                               const std::vector<const WrenchMatrix*>& task_vertices,
                               QDistanceState* state,
                               const std::vector<const BasisEntry*>& extra = {}) {
  std::vector<double> rho(task_vertices.size(), 0.0);
  if (wrenches.cols() < 7) return rho;
  const bool same_set = state->simplex != nullptr && state->wrenches.cols() == wrenches.cols() &&
                        state->wrenches == wrenches;
  if (!same_set) {
    if (state->simplex != nullptr) {
      state->pivots_before += state->simplex->pivots();
      state->accepted_before += state->simplex->suggestions_accepted();
    }
    state->simplex =
        std::make_unique<DenseSimplex>(wrenches, Eigen::VectorXd::Ones(wrenches.cols()));
    state->wrenches = wrenches;
    state->solved.clear();
    state->gauges.clear();
    state->pool.clear();
    state->not_closure = false;
  }
  if (state->not_closure) return rho;
  // Distinct nonzero vertices, indices into state->solved; the new ones are appended.
  std::vector<std::vector<int>> members(task_vertices.size());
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
      members[t].push_back(index);
    }
  }
  const std::size_t num_new = state->solved.size() - first_new;
  if (state->solved.empty()) return rho;
  state->gauges.resize(state->solved.size(), 0.0);
  if (num_new > 0) {
    WrenchMatrix fresh(6, static_cast<Eigen::Index>(num_new));
    for (std::size_t u = 0; u < num_new; ++u) fresh.col(u) = state->solved[first_new + u];
    bool first_lp = first_new == 0;
    const bool suggest = first_lp && !same_set && !state->first_basis.empty() && extra.empty();
    if (suggest) {
      state->simplex->SuggestBasis(state->first_basis);
      ++state->stats.suggested_bases;
    }
    for (const Eigen::Index k : WarmStartOrder(fresh)) {
      ++state->stats.lps;
      const Vertex q = fresh.col(k);
      if (!(first_lp && suggest)) {
        const BasisEntry* start = ChooseStart(q, state->pool, extra, state->simplex.get());
        if (start != nullptr && start->from_hand) ++state->stats.hand_starts;
      }
      if (state->simplex->Solve(q) != SimplexStatus::kOptimal) {
        state->not_closure = true;
        return rho;
      }
      state->gauges[first_new + k] = state->simplex->objective();
      if (state->simplex->has_basis()) {
        if (first_lp) state->first_basis = state->simplex->basis();
        if (state->pool.size() < kPoolSize) {
          state->pool.push_back({state->simplex->basis(), state->simplex->basis_inverse(),
                                 state->simplex->duals().head<6>(), false});
        }
      }
      first_lp = false;
    }
  }
  // rho below the closure tolerance (relative to the wrench scale) is no closure.
  const double scale = wrenches.colwise().norm().maxCoeff();
  for (std::size_t t = 0; t < task_vertices.size(); ++t) {
    double max_gauge = 0.0;
    double max_length = 0.0;
    for (const int u : members[t]) {
      max_gauge = std::max(max_gauge, state->gauges[u]);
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

double TaskRhoLp(const WrenchMatrix& wrenches, const Task& task) {
  QDistanceState state;
  return RhoOfTasks(wrenches, {&task.vertices}, &state)[0];
}

std::vector<double> TaskRhoLp(const WrenchMatrix& wrenches, const std::vector<Task>& tasks) {
  QDistanceState state;
  return RhoOfTasks(wrenches, VerticesOf(tasks), &state);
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
