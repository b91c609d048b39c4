#include "cograsp/config/config_reader.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cograsp/config/config_path.h"
#include "cograsp/config/safe_id.h"

namespace cograsp {
namespace {

std::string Short(double value) {
  char text[64];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

// "A", "A or B", "A, B or C".
std::string Alternatives(const std::vector<std::string>& choices) {
  std::string text;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (i > 0) text += i + 1 == choices.size() ? " or " : ", ";
    text += choices[i];
  }
  return text;
}

}  // namespace

std::string JoinKey(const std::string& parent, const std::string& name) {
  return parent.empty() ? name : parent + "." + name;
}

std::string IndexKey(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

bool Range::Contains(double value) const {
  const bool above = lo_open ? value > lo : value >= lo;
  const bool below = hi_open ? value < hi : value <= hi;
  return above && below;
}

std::string Range::Describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    return std::string("in ") + (lo_open ? "(" : "[") + Short(lo) + ", " + Short(hi) +
           (hi_open ? ")" : "]");
  }
  if (has_lo) return (lo_open ? "> " : ">= ") + Short(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + Short(hi);
  return "a number";
}

ConfigReader::ConfigReader(std::string source, ErrorPolicy policy)
    : source_(std::move(source)), policy_(std::move(policy)) {}

void ConfigReader::Fail(const std::string& key, const std::string& problem) const {
  const std::string message = FormatConfigMessage(source_, key, problem);
  if (policy_) policy_(message);
  throw ConfigError(message);
}

std::string ConfigReader::ReadText(const std::string& key) const {
  std::error_code error;
  std::ifstream in(source_, std::ios::binary);
  if (!in || std::filesystem::is_directory(source_, error)) Fail(key, "cannot be read");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

YAML::Node ConfigReader::Parse(const std::string& text) const {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    Fail("yaml", "malformed YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

void ConfigReader::RequireMap(const YAML::Node& node, const std::string& key) const {
  if (!node) Fail(key, "missing");
  if (!node.IsMap()) Fail(key, "expected a map");
}

void ConfigReader::CheckKeys(const YAML::Node& node, const std::string& key,
                             const std::set<std::string>& allowed) const {
  RequireMap(node, key);
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) Fail(key, "expected a map with text keys");
    const std::string name = entry.first.Scalar();
    if (!allowed.count(name)) Fail(JoinKey(key, name), "unknown key");
  }
}

void ConfigReader::CheckRange(double value, const std::string& key, const Range& range) const {
  if (!range.Contains(value)) Fail(key, "must be " + range.Describe() + ", got " + Short(value));
}

int ConfigReader::Integer(const YAML::Node& node, const std::string& key,
                          const Range& range) const {
  if (!node) Fail(key, "missing");
  if (!node.IsScalar()) Fail(key, "expected an integer");
  int value = 0;
  if (!YAML::convert<int>::decode(node, value)) {
    Fail(key, "cannot read '" + node.Scalar() + "': not an integer");
  }
  CheckRange(value, key, range);
  return value;
}

int ConfigReader::Integer(const YAML::Node& node, const std::string& key, int fallback,
                          const Range& range) const {
  return node ? Integer(node, key, range) : fallback;
}

double ConfigReader::Number(const YAML::Node& node, const std::string& key,
                            const Range& range) const {
  if (!node) Fail(key, "missing");
  if (!node.IsScalar()) Fail(key, "expected a number");
  double value = 0.0;
  if (!YAML::convert<double>::decode(node, value)) {
    Fail(key, "cannot read '" + node.Scalar() + "': not a number");
  }
  if (!std::isfinite(value)) Fail(key, "not a finite number");
  CheckRange(value, key, range);
  return value;
}

double ConfigReader::Number(const YAML::Node& node, const std::string& key, double fallback,
                            const Range& range) const {
  return node ? Number(node, key, range) : fallback;
}

std::vector<double> ConfigReader::Numbers(const YAML::Node& node, const std::string& key,
                                          std::size_t size) const {
  if (!node || !node.IsSequence() || node.size() != size) {
    Fail(key, "expected a list of " + std::to_string(size) + " numbers");
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < size; ++i) values.push_back(Number(node[i], IndexKey(key, i)));
  return values;
}

std::vector<YAML::Node> ConfigReader::ScalarOrList(const YAML::Node& node,
                                                   const std::string& key) const {
  if (!node) Fail(key, "missing");
  std::vector<YAML::Node> items;
  if (node.IsScalar()) {
    items.push_back(node);
  } else if (node.IsSequence()) {
    for (const auto& item : node) items.push_back(item);
  } else {
    Fail(key, "expected a value or a list");
  }
  if (items.empty()) Fail(key, "empty list");
  return items;
}

std::string ConfigReader::Choice(const YAML::Node& node, const std::string& key,
                                 const std::string& noun,
                                 const std::vector<std::string>& choices) const {
  const std::string value = Scalar<std::string>(node, key);
  CheckChoice(value, key, noun, choices);
  return value;
}

void ConfigReader::CheckChoice(const std::string& value, const std::string& key,
                               const std::string& noun,
                               const std::vector<std::string>& choices) const {
  for (const std::string& choice : choices) {
    if (choice == value) return;
  }
  Fail(key, "unknown " + noun + " '" + value + "' (expected " + Alternatives(choices) + ")");
}

std::string ConfigReader::ExistingFile(const std::string& path, const std::string& key) const {
  const std::string resolved = ResolveConfigPath(path, source_);
  std::error_code error;
  if (path.empty() || !std::filesystem::exists(resolved, error)) {
    Fail(key, "no such file '" + path + "'");
  }
  return resolved;
}

std::string ConfigReader::Id(const YAML::Node& node, const std::string& key) const {
  const std::string value = Scalar<std::string>(node, key);
  CheckId(value, key);
  return value;
}

void ConfigReader::CheckId(const std::string& value, const std::string& key) const {
  const std::string problem = IdProblem(value);
  if (!problem.empty()) Fail(key, problem);
}

}  // namespace cograsp
