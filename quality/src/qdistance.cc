#include <algorithm>
#include <cmath>
#include <limits>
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

// t_k = max{t : t q_k in co(W)} = 1 / gauge_{co W}(q_k) when 0 is inside co(W), and
// gauge(q) = min{1^T lambda : W lambda = q, lambda >= 0}. All these LPs share W and the
// costs, so each one warm-starts (dual simplex) from the previous optimal basis. Some q_k
// outside the cone of W (LP infeasible) means 0 is not inside co(W): rho = 0 for every task.
// Distinct vertices are solved once across tasks (the background vertices are shared).
std::vector<double> RhoOfTasks(const WrenchMatrix& wrenches,
                               const std::vector<const WrenchMatrix*>& task_vertices) {
  std::vector<double> rho(task_vertices.size(), 0.0);
  if (wrenches.cols() < 7) return rho;
  // Distinct nonzero vertices, and for each task the indices of its vertices among them.
  std::vector<Eigen::Matrix<double, 6, 1>> distinct;
  std::vector<std::vector<int>> members(task_vertices.size());
  for (std::size_t t = 0; t < task_vertices.size(); ++t) {
    const WrenchMatrix& vertices = *task_vertices[t];
    for (Eigen::Index k = 0; k < vertices.cols(); ++k) {
      if (vertices.col(k).isZero(0.0)) continue;
      int index = -1;
      for (std::size_t u = 0; u < distinct.size() && index < 0; ++u) {
        if (distinct[u] == vertices.col(k)) index = static_cast<int>(u);
      }
      if (index < 0) {
        index = static_cast<int>(distinct.size());
        distinct.push_back(vertices.col(k));
      }
      members[t].push_back(index);
    }
  }
  if (distinct.empty()) return rho;
  WrenchMatrix all(6, static_cast<Eigen::Index>(distinct.size()));
  for (std::size_t u = 0; u < distinct.size(); ++u) all.col(u) = distinct[u];
  DenseSimplex simplex(wrenches, Eigen::VectorXd::Ones(wrenches.cols()));
  Eigen::VectorXd gauge(all.cols());
  for (const Eigen::Index k : WarmStartOrder(all)) {
    if (simplex.Solve(all.col(k)) != SimplexStatus::kOptimal) return rho;
    gauge(k) = simplex.objective();
  }
  // rho below the closure tolerance (relative to the wrench scale) is no closure.
  const double scale = wrenches.colwise().norm().maxCoeff();
  for (std::size_t t = 0; t < task_vertices.size(); ++t) {
    double max_gauge = 0.0;
    double max_length = 0.0;
    for (const int u : members[t]) {
      max_gauge = std::max(max_gauge, gauge(u));
      max_length = std::max(max_length, all.col(u).norm());
    }
    if (!(max_gauge > 0.0)) continue;
    const double value = 1.0 / max_gauge;
    if (value * max_length > kClosureTolerance * scale) rho[t] = value;
  }
  return rho;
}

}  // namespace

double TaskRhoLp(const WrenchMatrix& wrenches, const Task& task) {
  return RhoOfTasks(wrenches, {&task.vertices})[0];
}

std::vector<double> TaskRhoLp(const WrenchMatrix& wrenches, const std::vector<Task>& tasks) {
  std::vector<const WrenchMatrix*> vertices;
  for (const Task& task : tasks) vertices.push_back(&task.vertices);
  return RhoOfTasks(wrenches, vertices);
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
  quality.signed_quality =
      quality.rho > 0.0 ? quality.rho : -TaskDistancePlus(wrenches, task);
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
