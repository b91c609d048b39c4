// libFuzzer target: the task library YAML reader (LoadTaskLibrary). Any input
// gives a library or a std::runtime_error "FILE: field: problem".
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "cograsp/quality/task.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = cograsp::fuzz::WriteScratch("fuzz_tasks.yaml", data, size);
  try {
    (void)cograsp::LoadTaskLibrary(path);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
