#pragma once
/// @file Fixtures for tests: shipped config paths and scratch files.

#include <string>

namespace cograsp::test {

/// Absolute path of a file under the repository's config/ (e.g. "hands/parallel_jaw.yaml").
std::string ConfigPath(const std::string& relative);

/// Absolute path of a file under the repository root.
std::string SourcePath(const std::string& relative);

/// A fresh directory under the system temp dir, removed with the object.
class ScratchDir {
 public:
  /// Creates a unique directory whose name starts with @p prefix.
  explicit ScratchDir(const std::string& prefix = "cograsp_test");
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  /// The directory.
  const std::string& path() const { return path_; }
  /// Writes @p contents to path()/name and returns the file's path.
  std::string Write(const std::string& name, const std::string& contents) const;

 private:
  std::string path_;
};

}  // namespace cograsp::test
