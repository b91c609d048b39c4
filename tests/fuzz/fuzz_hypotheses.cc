// libFuzzer target (campaigns only): the referee's conversion of a hypotheses
// sample (FromHypothesesMessage), which checks every field and then rebuilds
// each grasp on the demo trial's first hand and object. The input is the
// serialised payload (encapsulation header, then CDR), deserialised by the
// GuardedPubSubType the referee's reader uses; a payload it refuses is dropped.
// A converted sample must give a set or std::invalid_argument, never a crash.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "cograsp/dds/topics.h"
#include "cograsp/planning/metric.h"
#include "cograsp/planning/trial_cache.h"
#include "cograsp/protocol/convert.h"

namespace {

// The demo trial, its object, first hand and metric, loaded once.
struct Demo {
  Demo()
      : spec(cograsp::LoadTrial(std::string(COGRASP_SOURCE_DIR) + "/config/trials/box-T3-DE.yaml")),
        object(cograsp::LoadTrialObject(spec)),
        hand(cograsp::LoadTrialHand(spec, 0)),
        metric(cograsp::MakeMetric(spec.metric, spec.tasks_path)) {}
  cograsp::TrialSpec spec;
  cograsp::Object object;
  cograsp::Hand hand;
  cograsp::GraspMetric metric;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Demo demo;
  cograsp::dds::MessageTraits<cograsp::msg::Hypotheses>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  cograsp::msg::Hypotheses message;
  if (!type.deserialize(&payload, &message) || message.hypotheses().size() > 64) return 0;
  try {
    (void)cograsp::FromHypothesesMessage(message, demo.hand, demo.object, demo.metric);
  } catch (const cograsp::TrialError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
