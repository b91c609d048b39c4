#pragma once
/// @file The one way a cograsp program logs: spdlog's default logger writes one line
/// "PROGRAM: message" per message to stderr (stdout stays free for the program's output),
/// at the level of --log-level, else of $COGRASP_LOG_LEVEL, else info.
///
///   int main(int argc, char** argv) {
///     cograsp::ConfigureLogging("cograsp-plan");      // first: every message has this form
///     CLI::App app{...};
///     std::string log_level;
///     cograsp::AddLogLevelOption(app, &log_level);    // cograsp/logging/cli.h
///     try {
///       app.parse(argc, argv);
///       cograsp::SetLogLevel(log_level);
///     } catch (const CLI::ParseError& e) { ... } catch (const std::invalid_argument& e) {
///       spdlog::error("{}", e.what());                // "--log-level: unknown level 'loud' (...)"
///       return 2;
///     }
///     spdlog::info("...");
///   }

#include <optional>
#include <string>

#include <spdlog/spdlog.h>

namespace cograsp {

/// The environment variable that sets the level of a program run without --log-level.
inline constexpr const char* kLogLevelVariable = "COGRASP_LOG_LEVEL";

/// The level names --log-level and COGRASP_LOG_LEVEL accept, for help texts and messages:
/// "debug, info, warn, error, fatal, trace, off".
std::string LogLevelNames();

/// The spdlog level of @p name, ignoring case. The names are ROS 2's (debug, info, warn,
/// error, fatal; fatal is spdlog's critical), plus trace and off, and spdlog's own spellings
/// warning and critical. std::nullopt for any other name.
std::optional<spdlog::level::level_enum> ParseLogLevel(const std::string& name);

/// Makes spdlog's default logger the program's: a thread-safe stderr sink, flushed after
/// every message, pattern "PROGRAM: message", level info. Calling it again replaces the
/// logger. Never throws.
void ConfigureLogging(const std::string& program);

/// Sets the level of every logger: @p option when it is not empty (the --log-level value),
/// else $COGRASP_LOG_LEVEL when set and not empty, else info.
/// @throws std::invalid_argument "SOURCE: unknown level 'NAME' (LogLevelNames())", SOURCE
///         being "--log-level" or "COGRASP_LOG_LEVEL"; the level is then unchanged.
void SetLogLevel(const std::string& option);

}  // namespace cograsp
