// libFuzzer target: the trial YAML reader (ParseTrial, the entry point of
// LoadTrial). Any input must give a TrialSpec or a TrialError, nothing else.
#include <cstddef>
#include <cstdint>

#include "cograsp/planning/trial.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)cograsp::ParseTrial(cograsp::fuzz::Text(data, size),
                              cograsp::fuzz::ScratchDir() + "/fuzz.yaml");
  } catch (const cograsp::TrialError&) {
  }
  return 0;
}
