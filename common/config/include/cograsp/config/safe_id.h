#pragma once
/// @file Safe names: the one pattern trial, agent, hand and object ids must match,
/// because they become parts of file names and DDS keys.

#include <string>

namespace cograsp {

/// The documented pattern of an id, as text for messages.
inline constexpr const char* kIdPattern = "[A-Za-z0-9][A-Za-z0-9_.-]{0,63}";

/// True when @p value matches kIdPattern: 1 to 64 ASCII characters, the first a letter
/// or digit, the rest letters, digits, '_', '.' or '-'. "." and ".." never match (they
/// start with '.'), and no match contains '/' or a byte outside ASCII.
bool IsValidId(const std::string& value);

/// Empty when @p value is a valid id, else why not, e.g.
/// "'../../x' is not a valid id (expected [A-Za-z0-9][A-Za-z0-9_.-]{0,63})".
std::string IdProblem(const std::string& value);

/// @throws std::invalid_argument "FIELD: " + IdProblem(value) when @p value is not a
/// valid id. Command-line tools call this on their id arguments and exit 2 on it.
void ValidateId(const std::string& field, const std::string& value);

}  // namespace cograsp
