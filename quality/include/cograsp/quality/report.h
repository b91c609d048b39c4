#pragma once
/// @file The quality block shared by cograsp-quality, cograsp-grasp and the planners:
/// force closure, epsilon and, per task, rho and the signed quality.

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "cograsp/quality/quality.h"

namespace cograsp {

/// Quality of one wrench set: epsilon and every requested task, in request order.
struct QualityReport {
  EpsilonResult epsilon;                                  ///< NTS quality.
  std::vector<std::pair<std::string, TaskQuality>> tasks; ///< (task name, TS quality).
};

/// Wall-clock seconds of the two steps of one EvaluateGrasp call.
struct EvaluationTiming {
  double epsilon_s = 0.0;  ///< ComputeEpsilon.
  double tasks_s = 0.0;    ///< rho and the signed quality of every task.
};

/// Evaluates epsilon and every task of @p tasks on @p wrenches; when @p timing is not null,
/// the wall-clock time of each step (steady clock) is written to it.
QualityReport EvaluateGrasp(const WrenchMatrix& wrenches, const std::vector<Task>& tasks,
                            EvaluationTiming* timing = nullptr);

/// {"force_closure": b, "epsilon": e, "tasks": {"T1": {"rho": r, "signed": s}, ...}}.
nlohmann::json ToJson(const QualityReport& report);

}  // namespace cograsp
