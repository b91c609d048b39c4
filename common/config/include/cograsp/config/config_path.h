#pragma once
/// @file Where config files are found. A path named inside a config file resolves
/// relative to the file that names it; defaults and shipped files (config/tasks.yaml)
/// are found through one search path:
///   1. every folder of $COGRASP_CONFIG_PATH (separated by ':'), in order;
///   2. the project folder found from the running program: the nearest ancestor of
///      the executable's folder holding config/tasks.yaml (a build tree inside the
///      source tree), or holding share/cograsp/config/tasks.yaml (an installed tree,
///      which then searches share/cograsp).
/// A search-path folder holds the `config/` folder, so "config/tasks.yaml" names the
/// same file in the source tree and in each search folder.

#include <string>
#include <vector>

namespace cograsp {

/// The folders searched for shipped config files, in order (see the file comment).
std::vector<std::string> ConfigSearchPath();

/// The first existing @p relative under ConfigSearchPath(), or "" when none holds it.
std::string FindConfigFile(const std::string& relative);

/// Resolves a path named in a config file: absolute paths stay; a relative path is
/// tried against the working directory, then the folder of @p anchor_file, then
/// ConfigSearchPath(). Returns the first that exists, or @p path unchanged.
std::string ResolveConfigPath(const std::string& path, const std::string& anchor_file);

}  // namespace cograsp
