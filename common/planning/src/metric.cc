#include "cograsp/planning/metric.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace cograsp {
namespace {

// 12 signed axes, 32 signed pairs of axes (scaled to unit) and 84 directions
// drawn once from a fixed seed: fixed for every run, so bounds are reproducible.
Eigen::Matrix<double, 6, Eigen::Dynamic> MakeDirections() {
  std::vector<Eigen::Matrix<double, 6, 1>> dirs;
  for (int i = 0; i < 6; ++i) {
    for (double s : {1.0, -1.0}) {
      Eigen::Matrix<double, 6, 1> u = Eigen::Matrix<double, 6, 1>::Zero();
      u[i] = s;
      dirs.push_back(u);
    }
  }
  // Force-torque couples that gravity tasks load: (f_y, tau_a) pairs, all signs.
  for (int a = 3; a < 6; ++a) {
    for (int b : {0, 1, 2}) {
      for (double s : {1.0, -1.0}) {
        for (double t : {1.0, -1.0}) {
          Eigen::Matrix<double, 6, 1> u = Eigen::Matrix<double, 6, 1>::Zero();
          u[b] = s;
          u[a] = t;
          dirs.push_back(u.normalized());
        }
      }
    }
  }
  std::mt19937_64 rng(0x636f6772617370ULL);  // fixed: "cograsp".
  std::normal_distribution<double> n(0.0, 1.0);
  while (dirs.size() < 128) {
    Eigen::Matrix<double, 6, 1> u;
    for (int i = 0; i < 6; ++i) u[i] = n(rng);
    dirs.push_back(u.normalized());
  }
  Eigen::Matrix<double, 6, Eigen::Dynamic> m(6, static_cast<int>(dirs.size()));
  for (std::size_t k = 0; k < dirs.size(); ++k) m.col(static_cast<int>(k)) = dirs[k];
  return m;
}

Task UnitCrossPolytope() { return MakeCustomTask("L1", WrenchMatrix(6, 0), 1.0); }

}  // namespace

const Eigen::Matrix<double, 6, Eigen::Dynamic>& GraspMetric::Directions() {
  static const Eigen::Matrix<double, 6, Eigen::Dynamic> directions = MakeDirections();
  return directions;
}

GraspMetric::GraspMetric() : name_("NTS"), is_epsilon_(true), task_(UnitCrossPolytope()) {}

GraspMetric::GraspMetric(Task task) : name_(task.name), is_epsilon_(false), task_(std::move(task)) {
  const Eigen::VectorXd h_q = SupportFunction(task_.vertices, Directions());
  inverse_h_q_ = h_q.cwiseInverse();  // h_Q(u) > 0 since 0 is interior to Q.
  directions_dot_q_ = Directions().transpose() * task_.vertices;
  // The load vertices: the farthest from the origin, unless that is every vertex.
  const Eigen::VectorXd lengths = task_.vertices.colwise().norm();
  const double longest = lengths.size() > 0 ? lengths.maxCoeff() : 0.0;
  std::vector<Eigen::Index> load;
  for (Eigen::Index k = 0; k < lengths.size(); ++k) {
    if (longest > 0.0 && lengths[k] >= longest * (1.0 - 1e-9)) load.push_back(k);
  }
  if (static_cast<Eigen::Index>(load.size()) < task_.vertices.cols()) {
    load_task_.name = task_.name + "/load";
    load_task_.vertices.resize(6, static_cast<Eigen::Index>(load.size()));
    for (std::size_t v = 0; v < load.size(); ++v) {
      load_task_.vertices.col(static_cast<Eigen::Index>(v)) = task_.vertices.col(load[v]);
    }
  }
}

JointQuality GraspMetric::Evaluate(const WrenchMatrix& wrenches) const {
  JointQuality q;
  if (is_epsilon_) {
    const EpsilonResult e = ComputeEpsilon(wrenches);
    if (e.force_closure && e.epsilon > 0.0) {
      q.rho = e.epsilon;
      q.signed_quality = e.epsilon;
      q.status = JointStatus::kOk;
      return q;
    }
    q.signed_quality = -TaskDistancePlus(wrenches, task_);
    return q;
  }
  const TaskQuality t = EvaluateTask(wrenches, task_);
  q.rho = t.rho;
  q.signed_quality = t.signed_quality;
  q.status = t.rho > 0.0 ? JointStatus::kOk : JointStatus::kNotClosure;
  return q;
}

SupportTable GraspMetric::Support(const WrenchMatrix& wrenches) const {
  return SupportFunction(wrenches, Directions());
}

double GraspMetric::UpperBound(const SupportTable& h_w) const {
  const double b = is_epsilon_ ? h_w.minCoeff() : h_w.cwiseProduct(inverse_h_q_).minCoeff();
  return std::max(0.0, b);
}

double GraspMetric::UpperBoundOfMax(const SupportTable& a, const SupportTable& b) const {
  const double bound =
      is_epsilon_ ? a.cwiseMax(b).minCoeff() : a.cwiseMax(b).cwiseProduct(inverse_h_q_).minCoeff();
  return std::max(0.0, bound);
}

namespace {

// Descent budget of RefinedUpperBound: iterations per start, and starts (vertices).
constexpr int kRefineIterations = 60;
constexpr int kRefineStarts = 3;
// First step, relative to |u|; step k is that over sqrt(k + 1).
constexpr double kRefineStep = 0.25;

}  // namespace

double GraspMetric::RefinedUpperBound(const WrenchMatrix& w, const SupportTable& support,
                                      double target, const std::vector<BoundDirection>& hints,
                                      BoundDirection* found) const {
  const double table_bound = UpperBound(support);
  if (found) *found = BoundDirection{};
  if (w.cols() == 0 || !(table_bound > 0.0)) return table_bound;
  const auto& dirs = Directions();
  const double stop = target * (1.0 - 1e-6) / (1.0 + kRefinedSlack);
  double best = std::numeric_limits<double>::infinity();
  BoundDirection best_direction;
  Eigen::VectorXd s(w.cols());
  // The bound of direction u for vertex k (epsilon: k = 0, u normalised); +inf if none.
  auto value = [&](const Eigen::Matrix<double, 6, 1>& u, int k, Eigen::Index* argmax) {
    double scale = 1.0;
    if (is_epsilon_) {
      const double norm = u.norm();
      if (!(norm > 0.0)) return std::numeric_limits<double>::infinity();
      scale = 1.0 / norm;
    } else {
      const double dot = u.dot(task_.vertices.col(k));
      if (!(dot > 0.0)) return std::numeric_limits<double>::infinity();
      scale = 1.0 / dot;
    }
    s.noalias() = w.transpose() * u;
    return s.maxCoeff(argmax) * scale;
  };
  auto offer = [&](double v, const Eigen::Matrix<double, 6, 1>& u, int k) {
    if (v < best) {
      best = v;
      best_direction = {u, k};
    }
  };
  const int vertices = is_epsilon_ ? 1 : static_cast<int>(task_.vertices.cols());
  for (const BoundDirection& hint : hints) {
    if (best < stop) break;
    if (hint.vertex < 0 || hint.vertex >= vertices) continue;
    Eigen::Index i = 0;
    offer(value(hint.u, hint.vertex, &i), hint.u, hint.vertex);
  }
  if (is_epsilon_ && best >= stop) {
    Eigen::Index d = 0;
    support.minCoeff(&d);
    Eigen::Matrix<double, 6, 1> u = dirs.col(d);
    for (int it = 0; it < kRefineIterations && best >= stop; ++it) {
      u.normalize();
      Eigen::Index i = 0;
      offer(value(u, 0, &i), u, 0);
      Eigen::Matrix<double, 6, 1> g = w.col(i) - s[i] * u;
      const double norm = g.norm();
      if (!(norm > 1e-12)) break;
      u -= (kRefineStep / std::sqrt(it + 1.0) / norm) * g;
    }
  } else if (best >= stop) {
    // Table bound of each vertex k: min over directions with u^T q_k > 0 of h / u^T q_k.
    std::vector<std::pair<double, int>> order;  // (bound of vertex, vertex)
    std::vector<Eigen::Index> start(static_cast<std::size_t>(vertices), -1);
    for (int k = 0; k < vertices; ++k) {
      double b = std::numeric_limits<double>::infinity();
      for (Eigen::Index d = 0; d < dirs.cols(); ++d) {
        const double dot = directions_dot_q_(d, k);
        if (dot > 0.0 && support[d] / dot < b) {
          b = support[d] / dot;
          start[static_cast<std::size_t>(k)] = d;
        }
      }
      if (start[static_cast<std::size_t>(k)] >= 0) order.emplace_back(b, k);
    }
    std::sort(order.begin(), order.end());
    for (std::size_t o = 0; o < order.size() && o < kRefineStarts && best >= stop; ++o) {
      const int k = order[o].second;
      const Eigen::Matrix<double, 6, 1> q = task_.vertices.col(k);
      const Eigen::Index d = start[static_cast<std::size_t>(k)];
      Eigen::Matrix<double, 6, 1> u = dirs.col(d) / directions_dot_q_(d, k);
      const double step = kRefineStep * u.norm();
      const double qq = q.squaredNorm();
      for (int it = 0; it < kRefineIterations && best >= stop; ++it) {
        Eigen::Index i = 0;
        const double v = value(u, k, &i);
        if (!std::isfinite(v)) break;
        offer(v, u, k);
        Eigen::Matrix<double, 6, 1> g = w.col(i) - (w.col(i).dot(q) / qq) * q;
        const double norm = g.norm();
        if (!(norm > 1e-12)) break;
        u -= (step / std::sqrt(it + 1.0) / norm) * g;
      }
    }
  }
  if (!std::isfinite(best)) return table_bound;
  const double refined = std::max(0.0, best) * (1.0 + kRefinedSlack);
  if (refined >= table_bound) return table_bound;
  if (found) *found = best_direction;
  return refined;
}

double GraspMetric::VertexUpperBound(const WrenchMatrix& w) const {
  const double none = std::numeric_limits<double>::infinity();
  if (!has_vertex_bound() || w.cols() == 0) return none;
  const double t = TaskRhoLp(w, load_task_);
  if (!(t > 0.0) || !std::isfinite(t)) return none;
  return t * (1.0 + kRefinedSlack);
}

double GraspMetric::VertexUpperBound(const WrenchMatrix& w, const std::vector<VertexGauge>& starts,
                                     std::vector<VertexGauge>* gauges) const {
  const double none = std::numeric_limits<double>::infinity();
  gauges->clear();
  if (!has_vertex_bound() || w.cols() == 0) return none;
  *gauges = SolveVertexGauges(w, load_task_.vertices, starts);
  double largest = 0.0;
  for (const VertexGauge& g : *gauges) {
    if (!g.optimal) return none;
    largest = std::max(largest, g.gauge);
  }
  const double t = 1.0 / largest;
  if (!(t > 0.0) || !std::isfinite(t)) return none;
  return t * (1.0 + kRefinedSlack);
}

GraspMetric MakeMetric(const std::string& metric, const std::string& tasks_path) {
  if (metric == "NTS") return GraspMetric();
  const TaskLibrary library = LoadTaskLibrary(tasks_path);
  return GraspMetric(FindTask(library, metric));
}

}  // namespace cograsp
