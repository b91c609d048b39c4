#include "cograsp/test_support/support.h"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace cograsp::test {

std::string SourcePath(const std::string& relative) {
  return (std::filesystem::path(COGRASP_SOURCE_DIR) / relative).string();
}

std::string ConfigPath(const std::string& relative) { return SourcePath("config/" + relative); }

ScratchDir::ScratchDir(const std::string& prefix) {
  static std::atomic<int> counter{0};
  const auto dir = std::filesystem::temp_directory_path() /
                   (prefix + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::create_directories(dir);
  path_ = dir.string();
}

ScratchDir::~ScratchDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string ScratchDir::Write(const std::string& name, const std::string& contents) const {
  const std::string file = (std::filesystem::path(path_) / name).string();
  std::ofstream out(file, std::ios::binary);
  out << contents;
  if (!out) throw std::runtime_error(file + ": cannot write");
  return file;
}

}  // namespace cograsp::test
