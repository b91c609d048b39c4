#pragma once
/// @file The JSON object cograsp-grasp prints for a grasp, shared by the tool and the
/// Python module's grasp().

#include <vector>

#include <nlohmann/json.hpp>

#include "cograsp/model/grasp.h"
#include "cograsp/model/hand.h"
#include "cograsp/model/object.h"
#include "cograsp/quality/task.h"

namespace cograsp {

/// {"status", "joints" {name: value}, "palm_pose" {position, orientation}, "contacts"
/// [{link, position, normal}], "quality"}: the quality block of EvaluateGrasp over @p tasks
/// when there are contacts; with none, not force closure and every signed quality null.
nlohmann::json GraspJson(const GraspResult& grasp, const Hand& hand, const Object& object,
                         const std::vector<Task>& tasks);

}  // namespace cograsp
