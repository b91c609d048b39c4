#pragma once
/// @file Helpers shared by the libFuzzer targets (tests/fuzz/README.md).

#include <cstddef>
#include <cstdint>
#include <string>

namespace cograsp::fuzz {

/// A per-process scratch directory (removed at exit) in which every file of
/// the project's config/hands and config/objects is linked, so that a fuzzed
/// hand or object YAML written there resolves its URDF and mesh as the shipped
/// files do.
const std::string& ScratchDir();

/// Writes `size` bytes at `data` to ScratchDir()/name and returns the path.
std::string WriteScratch(const std::string& name, const std::uint8_t* data, std::size_t size);

/// The bytes as text.
inline std::string Text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace cograsp::fuzz
