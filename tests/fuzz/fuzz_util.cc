#include "fuzz_util.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace cograsp::fuzz {

namespace {

namespace fs = std::filesystem;

// Removes the scratch directory at exit (libFuzzer ends with exit()).
struct Scratch {
  Scratch() {
    path = (fs::temp_directory_path() / ("cograsp_fuzz_" + std::to_string(::getpid()))).string();
    fs::create_directories(path);
    for (const char* sub : {"config/hands", "config/objects"}) {
      std::error_code ignored;
      for (const auto& entry : fs::directory_iterator(fs::path(COGRASP_SOURCE_DIR) / sub)) {
        fs::create_symlink(entry.path(), fs::path(path) / entry.path().filename(), ignored);
      }
    }
  }
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  std::string path;
};

}  // namespace

const std::string& ScratchDir() {
  static const Scratch scratch;
  return scratch.path;
}

std::string WriteScratch(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = ScratchDir() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace cograsp::fuzz
