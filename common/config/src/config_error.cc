#include "cograsp/config/config_error.h"

namespace cograsp {

std::string FormatConfigMessage(const std::string& file, const std::string& key,
                                const std::string& problem) {
  return key.empty() ? file + ": " + problem : file + ": " + key + ": " + problem;
}

}  // namespace cograsp
