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

/// Evaluates epsilon and every task of @p tasks on @p wrenches.
QualityReport EvaluateGrasp(const WrenchMatrix& wrenches, const std::vector<Task>& tasks);

/// {"force_closure": b, "epsilon": e, "tasks": {"T1": {"rho": r, "signed": s}, ...}}.
nlohmann::json ToJson(const QualityReport& report);

}  // namespace cograsp
