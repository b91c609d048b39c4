#pragma once
/// @file One reader for every YAML config file (trial, experiment, hand, object, task).
/// It owns the diagnostic policy: each problem is reported once, as one line
/// "FILE: key: problem", with the same words for the same problem in every file:
///   missing | expected a map | expected a scalar | expected a number |
///   cannot read 'TEXT' | not a finite number | must be >= 1 | must be in (0, 1] |
///   unknown NOUN 'TEXT' (expected A, B or C) | unknown key | no such file 'PATH' |
///   'TEXT' is not a valid id (expected ...) | malformed YAML at line N: ...
/// Keys are dotted paths from the file's root: "trial.agents[1].id".

#include <functional>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "cograsp/config/config_error.h"

namespace cograsp {

/// "parent.name", or "name" when @p parent is empty.
std::string JoinKey(const std::string& parent, const std::string& name);

/// "parent[index]".
std::string IndexKey(const std::string& parent, std::size_t index);

/// An interval of allowed numbers; each end open or closed, or unbounded.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  /// [lo, inf).
  static Range AtLeast(double lo) {
    return {lo, std::numeric_limits<double>::infinity(), false, false};
  }
  /// (lo, inf).
  static Range Above(double lo) {
    return {lo, std::numeric_limits<double>::infinity(), true, false};
  }
  /// [lo, hi].
  static Range Closed(double lo, double hi) { return {lo, hi, false, false}; }
  /// (lo, hi].
  static Range LeftOpen(double lo, double hi) { return {lo, hi, true, false}; }

  bool Contains(double value) const;
  /// ">= 1", "> 0" or "in (0, 1]".
  std::string Describe() const;
};

/// Reads the YAML of one config file. Every check names the key; every failure goes
/// through Fail, which throws what the reader's error policy makes of the message
/// (ConfigError unless the loader gives its own, e.g. TrialError).
class ConfigReader {
 public:
  /// Builds the exception thrown for a formatted message.
  using ErrorPolicy = std::function<void(const std::string& message)>;

  /// @p source names the file in messages and anchors relative paths.
  explicit ConfigReader(std::string source, ErrorPolicy policy = nullptr);

  const std::string& source() const { return source_; }

  /// Throws "SOURCE: key: problem" through the error policy.
  [[noreturn]] void Fail(const std::string& key, const std::string& problem) const;

  /// The bytes of the file named by source(). Fails "KEY: cannot be read".
  std::string ReadText(const std::string& key = "file") const;
  /// Parses @p text. Fails "yaml: malformed YAML at line N: ...".
  YAML::Node Parse(const std::string& text) const;
  /// ReadText then Parse.
  YAML::Node Load() const { return Parse(ReadText()); }

  /// Fails "expected a map" unless @p node is a map.
  void RequireMap(const YAML::Node& node, const std::string& key) const;
  /// Fails "KEY.NAME: unknown key" for a key of the map @p node not in @p allowed.
  void CheckKeys(const YAML::Node& node, const std::string& key,
                 const std::set<std::string>& allowed) const;

  /// A required scalar converted to T (int, unsigned, bool, std::string, ...).
  template <typename T>
  T Scalar(const YAML::Node& node, const std::string& key) const {
    if (!node) Fail(key, "missing");
    if (!node.IsScalar()) Fail(key, "expected a scalar");
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      Fail(key, "cannot read '" + node.Scalar() + "'");
    }
  }
  /// An optional scalar: @p fallback when @p node is absent.
  template <typename T>
  T Scalar(const YAML::Node& node, const std::string& key, const T& fallback) const {
    return node ? Scalar<T>(node, key) : fallback;
  }

  /// An integer inside @p range.
  int Integer(const YAML::Node& node, const std::string& key, const Range& range) const;
  int Integer(const YAML::Node& node, const std::string& key, int fallback,
              const Range& range) const;

  /// A finite number inside @p range.
  double Number(const YAML::Node& node, const std::string& key, const Range& range = Range()) const;
  double Number(const YAML::Node& node, const std::string& key, double fallback,
                const Range& range) const;
  /// A list of exactly @p size finite numbers. Fails "expected a list of N numbers".
  std::vector<double> Numbers(const YAML::Node& node, const std::string& key,
                              std::size_t size) const;
  /// Fails "must be RANGE" unless @p range holds @p value.
  void CheckRange(double value, const std::string& key, const Range& range) const;

  /// One value or a non-empty list of values, as a list.
  std::vector<YAML::Node> ScalarOrList(const YAML::Node& node, const std::string& key) const;

  /// A required string that is one of @p choices.
  /// Fails "unknown NOUN 'TEXT' (expected A, B or C)".
  std::string Choice(const YAML::Node& node, const std::string& key, const std::string& noun,
                     const std::vector<std::string>& choices) const;
  /// Checks that @p value is one of @p choices (the same message as Choice).
  void CheckChoice(const std::string& value, const std::string& key, const std::string& noun,
                   const std::vector<std::string>& choices) const;

  /// A required string naming one enumerator of @p names.
  template <typename E>
  E Enum(const YAML::Node& node, const std::string& key, const std::string& noun,
         const std::vector<std::pair<std::string, E>>& names) const {
    const std::string text = Scalar<std::string>(node, key);
    std::vector<std::string> choices;
    for (const auto& [name, value] : names) {
      if (name == text) return value;
      choices.push_back(name);
    }
    CheckChoice(text, key, noun, choices);
    Fail(key, "unreachable");
  }
  /// An optional enum: @p fallback when @p node is absent.
  template <typename E>
  E Enum(const YAML::Node& node, const std::string& key, const std::string& noun,
         const std::vector<std::pair<std::string, E>>& names, E fallback) const {
    return node ? Enum(node, key, noun, names) : fallback;
  }

  /// @p path resolved with ResolveConfigPath against source(). Fails "no such file 'PATH'".
  std::string ExistingFile(const std::string& path, const std::string& key) const;
  /// A required path read from @p node, resolved and checked as above.
  std::string ExistingFile(const YAML::Node& node, const std::string& key) const {
    return ExistingFile(Scalar<std::string>(node, key), key);
  }

  /// A required id (see safe_id.h). Fails "'TEXT' is not a valid id (expected ...)".
  std::string Id(const YAML::Node& node, const std::string& key) const;
  /// Checks an id that did not come from a node (a default name, a generated id).
  void CheckId(const std::string& value, const std::string& key) const;

 private:
  std::string source_;
  ErrorPolicy policy_;
};

}  // namespace cograsp
