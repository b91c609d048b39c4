// libFuzzer target: the cograsp-quality JSON reader (ParseQualityInput), with
// the shipped task library. Any input gives a QualityInput or a
// std::invalid_argument naming the field (or a JSON parse error).
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cograsp/quality/task.h"
#include "fuzz_util.h"
#include "cograsp/quality/input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json json = nlohmann::json::parse(data, data + size, nullptr, false);
  if (json.is_discarded()) return 0;
  static const cograsp::TaskLibrary library =
      cograsp::LoadTaskLibrary(cograsp::DefaultTaskLibraryPath());
  try {
    (void)cograsp::ParseQualityInput(json, [] { return library; });
  } catch (const std::invalid_argument&) {
  } catch (const nlohmann::json::exception&) {
  }
  return 0;
}
