#include "cograsp/config/config_path.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace cograsp {
namespace {

namespace fs = std::filesystem;

constexpr const char* kMarker = "config/tasks.yaml";

bool Exists(const fs::path& path) {
  std::error_code error;
  return fs::exists(path, error);
}

std::vector<std::string> FromEnvironment() {
  std::vector<std::string> folders;
  const char* value = std::getenv("COGRASP_CONFIG_PATH");
  if (value == nullptr) return folders;
  std::string list = value;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t end = std::min(list.find(':', start), list.size());
    if (end > start) folders.push_back(list.substr(start, end - start));
    start = end + 1;
  }
  return folders;
}

// The project folder found by walking up from the running executable's folder.
std::string FromExecutable() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (error) return "";
  for (fs::path dir = exe.parent_path(); !dir.empty(); dir = dir.parent_path()) {
    if (Exists(dir / kMarker)) return dir.string();
    if (Exists(dir / "share/cograsp" / kMarker)) return (dir / "share/cograsp").string();
    if (dir == dir.root_path()) break;
  }
  return "";
}

}  // namespace

std::vector<std::string> ConfigSearchPath() {
  std::vector<std::string> folders = FromEnvironment();
  const std::string project = FromExecutable();
  if (!project.empty()) folders.push_back(project);
  return folders;
}

std::string FindConfigFile(const std::string& relative) {
  for (const std::string& folder : ConfigSearchPath()) {
    const fs::path candidate = fs::path(folder) / relative;
    if (Exists(candidate)) return candidate.string();
  }
  return "";
}

std::string ResolveConfigPath(const std::string& path, const std::string& anchor_file) {
  if (path.empty()) return path;
  const fs::path p(path);
  if (p.is_absolute() || Exists(p)) return path;
  const fs::path beside = fs::path(anchor_file).parent_path() / p;
  if (Exists(beside)) return beside.string();
  const std::string found = FindConfigFile(path);
  return found.empty() ? path : found;
}

}  // namespace cograsp
