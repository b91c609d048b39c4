#pragma once
/// @file The one place the Python module runs a trial. It calls the in-process trial
/// class cograsp-plan uses; when the pipelines become one class, re-point this function.

#include <string>

#include "cograsp/planning/result.h"

namespace cograsp {

/// Loads the trial file @p path and runs it in this process with @p threads worker
/// threads (0 = all cores), as cograsp-plan does; no files are written.
/// @throws std::invalid_argument with cograsp-plan's message when the trial, its object
/// or a hand cannot be loaded; std::runtime_error when the run itself fails.
TrialRecord RunTrialFile(const std::string& path, int threads);

}  // namespace cograsp
