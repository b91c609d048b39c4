#pragma once
/// @file The --log-level option of a CLI11 program (see logging.h for the whole pattern).

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "cograsp/logging/logging.h"

namespace cograsp {

/// Parses the command line into @p app, then sets the log level from @p level (the
/// --log-level value; see SetLogLevel). Returns the code the program exits with when it
/// should stop here: app.exit's after --help, 2 after one logged line for a bad argument or
/// level; std::nullopt to go on. The one way our programs report argument errors.
inline std::optional<int> ParseCommandLine(CLI::App& app, int argc, char** argv,
                                           const std::string& level) {
  try {
    app.parse(argc, argv);
    SetLogLevel(level);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    spdlog::error("{}", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  return std::nullopt;
}

/// Adds "--log-level LEVEL" to @p app, stored as text in @p level (left empty when the
/// option is absent). Pass it to SetLogLevel after parsing: the names are checked there, so
/// a bad level gives the same message in every program.
inline CLI::Option* AddLogLevelOption(CLI::App& app, std::string* level) {
  return app.add_option("--log-level", *level,
                        LogLevelNames() + " (default: $" + kLogLevelVariable + ", else info)");
}

}  // namespace cograsp
