// libFuzzer target: the experiment YAML reader (ParseExperiment, the entry
// point of LoadExperiment). Any input gives a spec or an ExperimentError.
#include <cstddef>
#include <cstdint>

#include "cograsp/experiment/experiment.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)cograsp::ParseExperiment(cograsp::fuzz::Text(data, size),
                                   cograsp::fuzz::ScratchDir() + "/fuzz.yaml");
  } catch (const cograsp::ExperimentError&) {
  }
  return 0;
}
