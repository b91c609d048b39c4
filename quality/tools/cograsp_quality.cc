/// @file cograsp-quality: reads contacts as JSON (a file or "-" for stdin) and prints
/// force closure, epsilon and the per-task rho and signed quality as one JSON object.
/// Usage: cograsp-quality [--tasks FILE] INPUT.json|-
/// Tasks file: --tasks FILE, else $COGRASP_TASKS, else the repository's config/tasks.yaml.

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cograsp/quality/input.h"
#include "cograsp/quality/report.h"

namespace {

constexpr const char* kUsage = "usage: cograsp-quality [--tasks FILE] INPUT.json|-";

int Fail(const std::string& message) {
  std::cerr << "cograsp-quality: " << message << "\n";
  return 2;
}

struct Arguments {
  std::string input;
  std::string tasks_file;
};

bool ParseArguments(int argc, char** argv, Arguments* args, std::string* error) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--tasks") {
      if (i + 1 >= argc) {
        *error = "--tasks: missing FILE";
        return false;
      }
      args->tasks_file = argv[++i];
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
  Arguments args;
  std::string error;
  if (!ParseArguments(argc, argv, &args, &error)) return Fail(error);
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
    const cograsp::QualityReport report = cograsp::EvaluateGrasp(wrenches, input.tasks);
    std::cout << cograsp::ToJson(report).dump() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "cograsp-quality: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
