/// @file cograsp-quality: reads contacts as JSON (a file or "-" for stdin) and prints
/// force closure, epsilon and the per-task rho and signed quality as one JSON object.
/// Usage: cograsp-quality [--tasks FILE] [--repeat K] [--log-level LEVEL] INPUT.json|-
/// Tasks file: --tasks FILE, else $COGRASP_TASKS, else the repository's config/tasks.yaml.
/// --repeat K evaluates the input K times in-process and adds
/// "timing": {"epsilon_s": median, "tasks_s": median} (wall-clock seconds) to the output.
/// Messages go through spdlog's default logger (common/logging), on stderr as
/// "cograsp-quality: message"; --log-level (debug, info, warn, error, fatal, trace, off;
/// default $COGRASP_LOG_LEVEL, else info) filters them.

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "cograsp/logging/logging.h"
#include "cograsp/quality/input.h"
#include "cograsp/quality/report.h"

namespace {

constexpr const char* kUsage =
    "usage: cograsp-quality [--tasks FILE] [--repeat K] [--log-level LEVEL] INPUT.json|-";

// Errors of the input or the arguments: one line, exit code 2.
int Fail(const std::string& message) {
  spdlog::error("{}", message);
  return 2;
}

struct Arguments {
  std::string input;
  std::string tasks_file;
  int repeat = 0;  // 0: no --repeat, no timing in the output
  std::string log_level;  // empty: $COGRASP_LOG_LEVEL, else info
};

bool ParsePositiveInt(const std::string& text, int* value) {
  if (text.empty() || text.size() > 9 ||
      !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return false;
  }
  *value = std::stoi(text);
  return *value > 0;
}

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

bool ParseArguments(int argc, char** argv, Arguments* args, std::string* error) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--tasks") {
      if (i + 1 >= argc) {
        *error = "--tasks: missing FILE";
        return false;
      }
      args->tasks_file = argv[++i];
    } else if (arg == "--repeat") {
      if (i + 1 >= argc || !ParsePositiveInt(argv[i + 1], &args->repeat)) {
        *error = "--repeat: K must be a positive integer";
        return false;
      }
      ++i;
    } else if (arg == "--log-level") {
      if (i + 1 >= argc) {
        *error = "--log-level: missing LEVEL";
        return false;
      }
      args->log_level = argv[++i];
    } else if (arg == "-h" || arg == "--help") {
      *error = kUsage;
      return false;
    } else if (args->input.empty() && (arg == "-" || arg.rfind("-", 0) != 0)) {
      args->input = arg;
    } else {
      *error = "unexpected argument '" + arg + "'; " + kUsage;
      return false;
    }
  }
  if (args->input.empty()) {
    *error = std::string("missing INPUT; ") + kUsage;
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  cograsp::ConfigureLogging("cograsp-quality");
  Arguments args;
  std::string error;
  if (!ParseArguments(argc, argv, &args, &error)) return Fail(error);
  try {
    cograsp::SetLogLevel(args.log_level);
  } catch (const std::invalid_argument& e) {
    return Fail(e.what());
  }
  std::string text;
  if (args.input == "-") {
    std::ostringstream buffer;
    buffer << std::cin.rdbuf();
    text = buffer.str();
  } else {
    std::ifstream file(args.input);
    if (!file) return Fail(args.input + ": cannot be read");
    std::ostringstream buffer;
    buffer << file.rdbuf();
    text = buffer.str();
  }
  const std::string source = args.input == "-" ? "<stdin>" : args.input;
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // e.g. "[json.exception.parse_error.101] parse error at line 1, column 3: ..." or a
    // number overflow ("1e400" is no double): drop the exception tag.
    const std::string what = e.what();
    return Fail(source + ": invalid JSON: " + what.substr(what.find(']') + 2));
  }
  const std::string tasks_file =
      args.tasks_file.empty() ? cograsp::DefaultTaskLibraryPath() : args.tasks_file;
  cograsp::QualityInput input;
  try {
    input = cograsp::ParseQualityInput(json, [&] { return cograsp::LoadTaskLibrary(tasks_file); });
  } catch (const std::invalid_argument& e) {
    return Fail(source + ": " + e.what());
  } catch (const std::runtime_error& e) {
    return Fail(e.what());  // the tasks file's own "FILE: field: problem"
  } catch (const std::exception& e) {
    return Fail(source + ": " + e.what());
  }
  try {
    const cograsp::WrenchMatrix wrenches = cograsp::PrimitiveWrenches(input.contacts, input.frame);
    spdlog::debug("{}: {} contacts, {} wrenches, {} tasks", source, input.contacts.size(),
                  wrenches.cols(), input.tasks.size());
    const int runs = std::max(1, args.repeat);
    std::vector<double> epsilon_s;
    std::vector<double> tasks_s;
    cograsp::QualityReport report;
    for (int run = 0; run < runs; ++run) {
      cograsp::EvaluationTiming timing;
      report = cograsp::EvaluateGrasp(wrenches, input.tasks, &timing);
      epsilon_s.push_back(timing.epsilon_s);
      tasks_s.push_back(timing.tasks_s);
    }
    nlohmann::json output = cograsp::ToJson(report);
    if (args.repeat > 0) {
      output["timing"] = {{"epsilon_s", Median(epsilon_s)}, {"tasks_s", Median(tasks_s)}};
      spdlog::debug("{} runs: epsilon {} s, tasks {} s (medians)", runs, Median(epsilon_s),
                    Median(tasks_s));
    }
    std::cout << output.dump() << "\n";
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
