#pragma once
/// @file
/// Typed DataWriter owning its DDS entity.

#include <chrono>
#include <cstddef>
#include <string>

#include "cograsp/dds/endpoint.h"
#include "cograsp/dds/participant.h"
#include "cograsp/dds/qos.h"
#include "cograsp/dds/topics.h"

namespace cograsp {
namespace dds {

/// Writes samples of message type `T` (e.g. msg::TrialSpec) on one topic.
/// Owns its DataWriter and one use of the shared topic; keeps the participant
/// alive until destroyed.
template <class T>
class Writer {
 public:
  /// Writer of `topic_name` with QoS `qos` (e.g. TrialSpecQos()).
  Writer(Participant& participant, const std::string& topic_name, const TopicQos& qos)
      : endpoint_(participant.core(), topic_name,
                  eprosima::fastdds::dds::TypeSupport(new typename MessageTraits<T>::PubSubType()),
                  qos) {}
  /// Writer of T's default topic (MessageTraits<T>::kTopic).
  Writer(Participant& participant, const TopicQos& qos)
      : Writer(participant, MessageTraits<T>::kTopic, qos) {}

  /// Publishes `sample`; false when Fast DDS refuses (e.g. resources or time-out).
  [[nodiscard]] bool Write(const T& sample) { return endpoint_.Write(const_cast<T*>(&sample)); }
  /// Number of readers currently matched.
  std::size_t matched_readers() const { return endpoint_.matched_readers(); }
  /// Waits until at least `count` readers are matched; false on time-out or interrupt.
  [[nodiscard]] bool WaitForReaders(std::size_t count, std::chrono::milliseconds timeout) const {
    return endpoint_.WaitForReaders(count, timeout);
  }
  /// Waits until every matched reader acknowledged every sample (call before a
  /// clean exit); false on time-out.
  [[nodiscard]] bool WaitForAcknowledgments(std::chrono::milliseconds timeout) {
    return endpoint_.WaitForAcknowledgments(timeout);
  }
  /// Topic name.
  const std::string& topic_name() const { return endpoint_.topic_name(); }
  /// This writer's handle, as readers see it in SampleMeta::writer.
  WriterHandle handle() const { return internal::ToWriterHandle(endpoint_.native().get_instance_handle()); }
  /// The Fast DDS writer (for inspection).
  eprosima::fastdds::dds::DataWriter& native() const { return endpoint_.native(); }

 private:
  internal::WriterEndpoint endpoint_;
};

}  // namespace dds
}  // namespace cograsp
