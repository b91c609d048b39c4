#pragma once
/// @file Parsing of the cograsp-quality JSON input (the schema of issue 2), shared by the
/// tool and the Python module's evaluate().

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cograsp/quality/contact.h"
#include "cograsp/quality/task.h"

namespace cograsp {

/// A parsed cograsp-quality input.
struct QualityInput {
  std::vector<Contact> contacts;  ///< with per-contact friction, edges and tangent resolved.
  WrenchFrame frame;              ///< centre (default origin) and R_max.
  std::vector<Task> tasks;        ///< requested tasks, in request order.
};

/// Parses @p json; tasks named in it are looked up in @p library (loaded lazily by
/// @p load_library, so a custom-tasks-only input does not need config/tasks.yaml).
/// @throws std::invalid_argument "field: problem" naming the offending field.
QualityInput ParseQualityInput(const nlohmann::json& json,
                               const std::function<TaskLibrary()>& load_library);

}  // namespace cograsp
