// libFuzzer target: the hand YAML reader (LoadHand). The file sits beside
// links to the shipped URDFs, so seeds from config/hands load whole hands.
// Any input gives a Hand or a std::runtime_error naming file and field.
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "cograsp/model/hand.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = cograsp::fuzz::WriteScratch("fuzz_hand.yaml", data, size);
  try {
    (void)cograsp::LoadHand(path);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
