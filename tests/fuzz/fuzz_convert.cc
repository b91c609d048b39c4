// libFuzzer target: the message conversions of common/protocol (convert.cc)
// on samples as a hostile peer could send them. The first byte picks the
// message (trial spec, observation, hypotheses); the rest is its CDR
// serialisation, deserialised as Fast DDS would and then converted. A sample
// that does not deserialise is dropped by Fast DDS; one that does must give a
// value or the exception the conversion documents (TrialError,
// std::invalid_argument), never a crash.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>

#include "cograsp/planning/in_process_trial.h"
#include "cograsp/planning/metric.h"
#include "cograsp/protocol/convert.h"

namespace {

// The demo trial, its object, first hand and metric, loaded once.
struct Demo {
  Demo()
      : spec(cograsp::LoadTrial(std::string(COGRASP_SOURCE_DIR) +
                                "/config/trials/box-T3-DE.yaml")),
        object(cograsp::LoadTrialObject(spec)),
        hand(cograsp::LoadTrialHand(spec, 0)),
        metric(cograsp::MakeMetric(spec.metric, spec.tasks_path)) {}
  cograsp::TrialSpec spec;
  cograsp::Object object;
  cograsp::Hand hand;
  cograsp::GraspMetric metric;
};

const Demo& TheDemo() {
  static const Demo demo;
  return demo;
}

// Deserialises `message` from the bytes as Fast DDS's generated PubSubType
// does (encapsulation header first); false when the bytes are not a sample.
template <class Message>
bool Deserialize(const std::uint8_t* data, std::size_t size, Message* message) {
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(const_cast<std::uint8_t*>(data)),
                                       size);
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                             eprosima::fastcdr::Cdr::DDS_CDR);
  try {
    cdr.read_encapsulation();
    message->deserialize(cdr);
  } catch (const eprosima::fastcdr::exception::Exception&) {
    return false;
  } catch (const std::bad_alloc&) {
    return false;  // a length beyond the buffer: Fast DDS drops such a sample too
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const Demo& demo = TheDemo();
  const std::uint8_t kind = data[0] % 3;
  ++data;
  --size;
  try {
    if (kind == 0) {
      cograsp::msg::TrialSpec message;
      if (Deserialize(data, size, &message)) (void)cograsp::FromTrialSpecMessage(message);
    } else if (kind == 1) {
      cograsp::msg::Observation message;
      if (Deserialize(data, size, &message)) {
        (void)cograsp::FromObservationMessage(message, demo.spec);
      }
    } else {
      cograsp::msg::Hypotheses message;
      if (Deserialize(data, size, &message) && message.hypotheses().size() <= 64) {
        (void)cograsp::FromHypothesesMessage(message, demo.hand, demo.object, demo.metric);
      }
    }
  } catch (const cograsp::TrialError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
