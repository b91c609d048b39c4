#include "cograsp/planning/metric.h"

#include <algorithm>
#include <random>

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

Task UnitCrossPolytope() {
  return MakeCustomTask("L1", WrenchMatrix(6, 0), 1.0);
}

}  // namespace

const Eigen::Matrix<double, 6, Eigen::Dynamic>& GraspMetric::Directions() {
  static const Eigen::Matrix<double, 6, Eigen::Dynamic> directions = MakeDirections();
  return directions;
}

GraspMetric::GraspMetric() : name_("NTS"), is_epsilon_(true), task_(UnitCrossPolytope()) {}

GraspMetric::GraspMetric(Task task)
    : name_(task.name), is_epsilon_(false), task_(std::move(task)) {
  const Eigen::VectorXd h_q = SupportFunction(task_.vertices, Directions());
  inverse_h_q_ = h_q.cwiseInverse();  // h_Q(u) > 0 since 0 is interior to Q.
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

GraspMetric MakeMetric(const std::string& metric, const std::string& tasks_path) {
  if (metric == "NTS") return GraspMetric();
  const TaskLibrary library = LoadTaskLibrary(tasks_path);
  return GraspMetric(FindTask(library, metric));
}

}  // namespace cograsp
