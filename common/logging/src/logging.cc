#include "cograsp/logging/logging.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <utility>

#include <spdlog/sinks/stdout_sinks.h>

namespace cograsp {
namespace {

struct NamedLevel {
  const char* name;
  spdlog::level::level_enum level;
};

// The names LogLevelNames lists come first; the spdlog spellings are accepted too.
constexpr NamedLevel kLevels[] = {
    {"debug", spdlog::level::debug}, {"info", spdlog::level::info},
    {"warn", spdlog::level::warn},   {"error", spdlog::level::err},
    {"fatal", spdlog::level::critical}, {"trace", spdlog::level::trace},
    {"off", spdlog::level::off},     {"warning", spdlog::level::warn},
    {"critical", spdlog::level::critical}};
constexpr std::size_t kListedLevels = 7;

std::string Lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// The level named by @p name, read from @p source ("--log-level" or the variable).
spdlog::level::level_enum LevelOf(const std::string& source, const std::string& name) {
  const std::optional<spdlog::level::level_enum> level = ParseLogLevel(name);
  if (!level) {
    throw std::invalid_argument(source + ": unknown level '" + name + "' (" + LogLevelNames() +
                                ")");
  }
  return *level;
}

}  // namespace

std::string LogLevelNames() {
  std::string names;
  for (std::size_t i = 0; i < kListedLevels; ++i) {
    names += (i ? ", " : "") + std::string(kLevels[i].name);
  }
  return names;
}

std::optional<spdlog::level::level_enum> ParseLogLevel(const std::string& name) {
  const std::string key = Lowercase(name);
  for (const NamedLevel& l : kLevels) {
    if (key == l.name) return l.level;
  }
  return std::nullopt;
}

void ConfigureLogging(const std::string& program) {
  auto logger =
      std::make_shared<spdlog::logger>(program, std::make_shared<spdlog::sinks::stderr_sink_mt>());
  logger->set_pattern("%n: %v");
  logger->set_level(spdlog::level::info);
  logger->flush_on(spdlog::level::trace);
  spdlog::set_default_logger(std::move(logger));
}

void SetLogLevel(const std::string& option) {
  const char* variable = std::getenv(kLogLevelVariable);
  spdlog::level::level_enum level = spdlog::level::info;
  if (!option.empty()) {
    level = LevelOf("--log-level", option);
  } else if (variable != nullptr && *variable != '\0') {
    level = LevelOf(kLogLevelVariable, variable);
  }
  spdlog::set_level(level);
}

}  // namespace cograsp
