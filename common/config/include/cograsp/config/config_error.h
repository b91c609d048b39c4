#pragma once
/// @file The one error of every config file reader: a single line "FILE: key: problem".

#include <stdexcept>
#include <string>

namespace cograsp {

/// A bad config file. what() is one line, "FILE: key: problem".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "FILE: key: problem" (the key is left out when empty: "FILE: problem").
std::string FormatConfigMessage(const std::string& file, const std::string& key,
                                const std::string& problem);

}  // namespace cograsp
