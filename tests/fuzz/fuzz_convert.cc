// libFuzzer target: what an agent or the referee does with a trial spec, an
// observation or a hypotheses sample as a hostile peer could send it. The first
// byte picks the message (trial spec, observation, hypotheses); the rest is its
// serialised payload (encapsulation header, then CDR), deserialised by the same
// GuardedPubSubType the nodes' readers use. A payload that does not deserialise
// is dropped (deserialize returns false: Fast DDS drops the sample); one that does
// is converted as the nodes do (trial spec and observation), and must give a value
// or the exception the conversion documents (TrialError, std::invalid_argument),
// never a crash. The hypotheses' conversion is fuzz_hypotheses (campaigns only).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "cograsp/dds/topics.h"
#include "cograsp/planning/trial.h"
#include "cograsp/protocol/convert.h"

namespace {

// The demo trial, against which observations are checked.
const cograsp::TrialSpec& DemoTrial() {
  static const cograsp::TrialSpec spec =
      cograsp::LoadTrial(std::string(COGRASP_SOURCE_DIR) + "/config/trials/box-T3-DE.yaml");
  return spec;
}

// Deserialises the bytes as the nodes' readers do; false when they drop them.
template <class Message>
bool Deserialize(const std::uint8_t* data, std::size_t size, Message* message) {
  typename cograsp::dds::MessageTraits<Message>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  return type.deserialize(&payload, message);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const cograsp::TrialSpec& demo = DemoTrial();
  const std::uint8_t kind = data[0] % 3;
  ++data;
  --size;
  try {
    if (kind == 0) {
      cograsp::msg::TrialSpec message;
      if (Deserialize(data, size, &message)) (void)cograsp::FromTrialSpecMessage(message);
    } else if (kind == 1) {
      cograsp::msg::Observation message;
      if (Deserialize(data, size, &message)) (void)cograsp::FromObservationMessage(message, demo);
    } else {
      cograsp::msg::Hypotheses message;
      (void)Deserialize(data, size, &message);
    }
  } catch (const cograsp::TrialError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
