// Writes the seed corpora of fuzz_convert and fuzz_hypotheses from the demo
// trial: its spec message, an observation and a hypotheses message, each as its
// serialised payload (as Fast DDS puts it on the wire); for fuzz_convert, after
// one byte that picks the message.
//   fuzz_convert_seeds CONVERT_DIR HYPOTHESES_DIR
#include <cstdint>
#include <fstream>
#include <iostream>
#include <string>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "cograsp/msg/HypothesesPubSubTypes.h"
#include "cograsp/msg/ObservationPubSubTypes.h"
#include "cograsp/msg/TrialSpecPubSubTypes.h"
#include "cograsp/planning/trial_cache.h"
#include "cograsp/protocol/convert.h"

namespace {

// kind < 0: no kind byte.
template <class PubSubType, class Message>
bool WriteSeed(const std::string& path, int kind, Message message) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&message)());
  if (!type.serialize(&message, &payload)) return false;
  std::ofstream out(path, std::ios::binary);
  if (kind >= 0) out.put(static_cast<char>(kind));
  out.write(reinterpret_cast<const char*>(payload.data), payload.length);
  return static_cast<bool>(out);
}

cograsp::msg::Pose SomePose() {
  cograsp::msg::Pose pose;
  pose.position({0.01, 0.0, 0.09});
  pose.orientation({1.0, 0.0, 0.0, 0.0});
  return pose;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: fuzz_convert_seeds CONVERT_DIR HYPOTHESES_DIR\n";
    return 2;
  }
  const std::string out = argv[1];
  const std::string out_hypotheses = argv[2];
  const std::string trial_path = std::string(COGRASP_SOURCE_DIR) + "/config/trials/box-T3-DE.yaml";
  const cograsp::TrialSpec spec = cograsp::LoadTrial(trial_path);
  const cograsp::Object object = cograsp::LoadTrialObject(spec);
  std::vector<cograsp::Hand> hands;
  for (int k = 0; k < static_cast<int>(spec.agents.size()); ++k) {
    hands.push_back(cograsp::LoadTrialHand(spec, k));
  }
  const cograsp::msg::TrialSpec spec_message = cograsp::ToTrialSpecMessage(spec, 0, object, hands);

  cograsp::msg::Observation observation;
  observation.trial_id(spec.id);
  observation.observed_agent(spec.agents.at(0).id);
  observation.recipient(spec.agents.at(1).id);
  observation.pose_op(SomePose());

  cograsp::msg::Hypotheses hypotheses;
  hypotheses.trial_id(spec.id);
  hypotheses.agent_id(spec.agents.at(0).id);
  hypotheses.hand_id(hands.at(0).name());
  for (int i = 0; i < 2; ++i) {
    cograsp::msg::Hypothesis h;
    h.pose_op(SomePose());
    h.joints(std::vector<double>(hands.at(0).joints().size(), 0.5));
    h.quality_nts(0.1);
    h.quality_ts(0.2);
    hypotheses.hypotheses().push_back(h);
  }
  const bool ok =
      WriteSeed<cograsp::msg::TrialSpecPubSubType>(out + "/trial_spec", 0, spec_message) &&
      WriteSeed<cograsp::msg::ObservationPubSubType>(out + "/observation", 1, observation) &&
      WriteSeed<cograsp::msg::HypothesesPubSubType>(out + "/hypotheses", 2, hypotheses) &&
      WriteSeed<cograsp::msg::HypothesesPubSubType>(out_hypotheses + "/hypotheses", -1, hypotheses);
  return ok ? 0 : 1;
}
