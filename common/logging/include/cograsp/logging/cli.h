#pragma once
/// @file The --log-level option of a CLI11 program (see logging.h for the whole pattern).

#include <string>

#include <CLI/CLI.hpp>

#include "cograsp/logging/logging.h"

namespace cograsp {

/// Adds "--log-level LEVEL" to @p app, stored as text in @p level (left empty when the
/// option is absent). Pass it to SetLogLevel after parsing: the names are checked there, so
/// a bad level gives the same message in every program.
inline CLI::Option* AddLogLevelOption(CLI::App& app, std::string* level) {
  return app.add_option("--log-level", *level,
                        LogLevelNames() + " (default: $" + kLogLevelVariable + ", else info)");
}

}  // namespace cograsp
