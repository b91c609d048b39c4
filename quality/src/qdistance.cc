#include <algorithm>
#include <cmath>
#include <limits>

#include "cograsp/quality/quality.h"
#include "dense_simplex.h"

namespace cograsp {

namespace {

using internal::DenseSimplex;
using internal::SimplexStatus;

}  // namespace

// t_k = max{t : t q_k in co(W)} = 1 / gauge_{co W}(q_k) when 0 is inside co(W), and
// gauge(q) = min{1^T lambda : W lambda = q, lambda >= 0}. All K LPs share W and the costs,
// so each one warm-starts (dual simplex) from the previous optimal basis. Some q_k outside
// the cone of W (LP infeasible) means 0 is not inside co(W): rho = 0.
double TaskRhoLp(const WrenchMatrix& wrenches, const Task& task) {
  if (wrenches.cols() < 7 || task.vertices.cols() == 0) return 0.0;
  DenseSimplex simplex(wrenches, Eigen::VectorXd::Ones(wrenches.cols()));
  double max_gauge = 0.0;
  for (Eigen::Index k = 0; k < task.vertices.cols(); ++k) {
    const Eigen::VectorXd q = task.vertices.col(k);
    if (q.isZero(0.0)) continue;
    if (simplex.Solve(q) != SimplexStatus::kOptimal) return 0.0;
    max_gauge = std::max(max_gauge, simplex.objective());
  }
  if (!(max_gauge > 0.0)) return 0.0;
  const double rho = 1.0 / max_gauge;
  // rho below the closure tolerance (relative to the wrench scale) is no closure.
  const double scale = wrenches.colwise().norm().maxCoeff();
  const double q_scale = task.vertices.colwise().norm().maxCoeff();
  return rho * q_scale > kClosureTolerance * scale ? rho : 0.0;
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
