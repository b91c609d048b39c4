#include "cograsp/config/safe_id.h"

#include <stdexcept>

namespace cograsp {
namespace {

constexpr std::size_t kMaxIdLength = 64;

bool IsAsciiAlnum(char ch) {
  return (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9');
}

}  // namespace

bool IsValidId(const std::string& value) {
  if (value.empty() || value.size() > kMaxIdLength || !IsAsciiAlnum(value[0])) return false;
  for (char ch : value) {
    if (!IsAsciiAlnum(ch) && ch != '_' && ch != '.' && ch != '-') return false;
  }
  return true;
}

std::string IdProblem(const std::string& value) {
  if (IsValidId(value)) return "";
  return "'" + value + "' is not a valid id (expected " + kIdPattern + ")";
}

void ValidateId(const std::string& field, const std::string& value) {
  const std::string problem = IdProblem(value);
  if (!problem.empty()) throw std::invalid_argument(field + ": " + problem);
}

}  // namespace cograsp
