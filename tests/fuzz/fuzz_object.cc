// libFuzzer target: the object YAML reader (LoadObject of a .yaml file). The
// file sits beside links to the shipped meshes. Any input gives an Object or a
// std::runtime_error naming file and field.
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "cograsp/model/object.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = cograsp::fuzz::WriteScratch("fuzz_object.yaml", data, size);
  try {
    (void)cograsp::LoadObject(path);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
