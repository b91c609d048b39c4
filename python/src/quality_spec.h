#pragma once
/// @file evaluate()'s direct conversions: a Python spec dict straight into the
/// cograsp::QualityInput that ParseQualityInput builds from the same document, and a
/// QualityReport straight into the dict that ToJson + PythonFromJson would give, without
/// an nlohmann::json in between (the speed reason is in python/README.md).
///
/// The direct converter only *accepts* or *declines*: it never words an error. Whenever
/// the JSON route (JsonFromPython + ParseQualityInput) would fail, or the value is one it
/// does not handle itself, it declines and the caller runs the JSON route, which raises
/// the library's own message. So the error messages stay the library's, by construction.

#include <optional>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "cograsp/quality/input.h"
#include "cograsp/quality/report.h"

namespace cograsp {

/// A spec converted with the GIL held; the named tasks are resolved later, without it.
struct DirectSpec {
  QualityInput input;                     ///< contacts, frame, custom tasks (if any).
  bool library_tasks = false;             ///< tasks come from the task library ...
  bool all_library_tasks = false;         ///< ... all of them ("tasks" absent) ...
  std::vector<std::string> task_names;    ///< ... or these, in request order.
};

/// Builds the interned keys and finds numpy.ndarray; call once at import, with the GIL.
void InitDirectSpec();

/// @p spec as ParseQualityInput(JsonFromPython(spec)) would read it, or nullopt when the
/// JSON route must handle it (it is invalid, or uses a value this converter leaves to the
/// JSON route). Needs the GIL; never throws for a bad spec (it declines).
std::optional<DirectSpec> DirectSpecFromPython(pybind11::handle spec);

/// Fills @p spec.input.tasks from @p library (no GIL needed). Returns false when a named
/// task is not in the library (the JSON route then words the error).
bool ResolveLibraryTasks(DirectSpec& spec, const TaskLibrary& library);

/// {"epsilon": e, "force_closure": b, "tasks": {name: {"rho": r, "signed": s}}}, in the
/// key order of PythonFromJson(ToJson(report)). Needs the GIL.
pybind11::object PythonFromReport(const QualityReport& report);

}  // namespace cograsp
