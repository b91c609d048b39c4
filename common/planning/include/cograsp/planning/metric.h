#pragma once
/// @file The quality a trial optimises (a task's rho, or epsilon for "NTS") and
/// its support-function upper bounds (DESIGN §9).

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cograsp/planning/joint_quality.h"
#include "cograsp/quality/quality.h"
#include "cograsp/quality/task.h"

namespace cograsp {

/// Support values h_W(u) of a wrench set over GraspMetric's fixed directions.
using SupportTable = Eigen::VectorXd;

/// A direction u of a bound h_W(u) / (u^T q_vertex) (tasks), or h_W(u / |u|)
/// (epsilon: vertex 0).
struct BoundDirection {
  Eigen::Matrix<double, 6, 1> u = Eigen::Matrix<double, 6, 1>::Zero();
  int vertex = -1;  ///< the vertex of Q it bounds; -1: none (not a direction).
};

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

  /// UpperBound(a.cwiseMax(b)) without building the united table.
  double UpperBoundOfMax(const SupportTable& a, const SupportTable& b) const;

  /// An exact upper bound on Evaluate(W).rho that is usually much tighter than
  /// UpperBound(Support(W)), for about a hundred products W^T u (tens of
  /// microseconds, against a millisecond for Evaluate). Every direction u gives a
  /// bound: h_W(u) / (u^T q_k) for a vertex q_k of Q with u^T q_k > 0 (since rho q_k
  /// is in co W), or h_W(u) for a unit u (epsilon). Starting from the table's best
  /// direction for each vertex (the vertices with the lowest table bounds first), a
  /// projected subgradient descent on h_W(u) over {u : u^T q_k = 1} (for epsilon:
  /// the unit sphere) lowers it; the least value found, raised by kRefinedSlack
  /// relative (round-off in the LP), never above UpperBound(support_of_w). It stops early
  /// once below @p target. @p support_of_w is Support(W) (or an upper bound of it
  /// element-wise, such as the max of the hypotheses' tables).
  ///
  /// @p hints are directions tried first (directions that bounded similar wrench
  /// sets, such as the tuples before with one hypothesis changed); the descent
  /// runs only when none of them bounds below @p target. When @p found is not
  /// null it gets the direction of the value returned (vertex -1 if that is the
  /// table's bound).
  double RefinedUpperBound(const WrenchMatrix& wrenches, const SupportTable& support_of_w,
                           double target, const std::vector<BoundDirection>& hints = {},
                           BoundDirection* found = nullptr) const;

  /// An exact upper bound on Evaluate(W).rho from the LPs of part of Q's vertices:
  /// rho = min_k t_k over every vertex q_k of Q, t_k = max{t : t q_k in co W}, so the
  /// minimum over any subset bounds it. The subset is the vertices farthest from the
  /// origin (a standard task's load vertices f + sum_a s_a tau e_a): they decide rho
  /// unless a background vertex +-delta e_i does, and then the value is rho itself up
  /// to round-off. One TaskRhoLp of those vertices (T4: 4 of 16 LPs, about 0.4 of
  /// Evaluate's time on the beam), raised by kRefinedSlack relative (round-off between
  /// two LP runs). +infinity (no information) for epsilon, when every vertex is a
  /// load vertex (the LPs would be Evaluate's), and when the LP gives no positive value.
  double VertexUpperBound(const WrenchMatrix& wrenches) const;

  /// As VertexUpperBound(W), from SolveVertexGauges over the load vertices with @p starts
  /// (empty, or one per load vertex, in the order of load_vertices()); each load vertex's
  /// optimum, basis and duals go to @p gauges (not null). The same bound up to the LP's
  /// round-off, which kRefinedSlack covers; +infinity when a load vertex's LP has no optimum.
  double VertexUpperBound(const WrenchMatrix& wrenches, const std::vector<VertexGauge>& starts,
                          std::vector<VertexGauge>* gauges) const;

  /// The vertices of VertexUpperBound's LPs (6 x K; empty when has_vertex_bound() is false).
  const WrenchMatrix& load_vertices() const { return load_task_.vertices; }

  /// True when VertexUpperBound can return a finite bound (a task metric).
  bool has_vertex_bound() const { return load_task_.vertices.cols() > 0; }

  /// Relative slack added to RefinedUpperBound's value.
  static constexpr double kRefinedSlack = 1e-7;

  /// The fixed unit directions u (6 x D), the same for every metric.
  static const Eigen::Matrix<double, 6, Eigen::Dynamic>& Directions();

 private:
  std::string name_;
  bool is_epsilon_ = true;
  Task task_;                         // the task, or the L1 ball for epsilon's signed value.
  Eigen::VectorXd inverse_h_q_;       // 1 / h_Q(u) (tasks only).
  Eigen::MatrixXd directions_dot_q_;  // u_d^T q_k (directions x vertices; tasks only).
  Task load_task_;                    // the vertices of Q farthest from the origin (tasks only).
};

/// The metric a trial names ("NTS" or a task of the library at @p tasks_path).
GraspMetric MakeMetric(const std::string& metric, const std::string& tasks_path);

}  // namespace cograsp
