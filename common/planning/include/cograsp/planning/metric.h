#pragma once
/// @file The quality a trial optimises (a task's rho, or epsilon for "NTS") and
/// its support-function upper bounds (DESIGN §9).

#include <string>

#include <Eigen/Core>

#include "cograsp/planning/joint_quality.h"
#include "cograsp/quality/quality.h"
#include "cograsp/quality/task.h"

namespace cograsp {

/// Support values h_W(u) of a wrench set over GraspMetric's fixed directions.
using SupportTable = Eigen::VectorXd;

/// A trial's metric. For a task: rho_Q and signed rho_Q - d_Q^+. For NTS:
/// epsilon, and for non-closure sets the signed value -d^+ with Q the unit
/// cross-polytope co{+-e_i} (the L1 ball), so that rankings still order them.
class GraspMetric {
 public:
  /// epsilon ("NTS").
  GraspMetric();
  /// rho of @p task.
  explicit GraspMetric(Task task);

  /// "NTS" or the task's name.
  const std::string& name() const { return name_; }
  /// True for epsilon.
  bool is_epsilon() const { return is_epsilon_; }

  /// The quality of a (feasible) wrench set.
  JointQuality Evaluate(const WrenchMatrix& wrenches) const;

  /// h_W over the fixed directions.
  SupportTable Support(const WrenchMatrix& wrenches) const;

  /// An exact upper bound on Evaluate(W).rho from W's support table:
  /// min_u h_W(u) for epsilon, min_u h_W(u) / h_Q(u) for a task; never below 0.
  double UpperBound(const SupportTable& support_of_w) const;

  /// The fixed unit directions u (6 x D), the same for every metric.
  static const Eigen::Matrix<double, 6, Eigen::Dynamic>& Directions();

 private:
  std::string name_;
  bool is_epsilon_ = true;
  Task task_;          // the task, or the L1 ball for epsilon's signed value.
  Eigen::VectorXd inverse_h_q_;  // 1 / h_Q(u) (tasks only).
};

/// The metric a trial names ("NTS" or a task of the library at @p tasks_path).
GraspMetric MakeMetric(const std::string& metric, const std::string& tasks_path);

}  // namespace cograsp
