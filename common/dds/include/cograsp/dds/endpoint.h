#pragma once
/// @file
/// Untyped halves of Writer and Reader (internal; use writer.h and reader.h).

#include <array>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "cograsp/dds/participant.h"
#include "cograsp/dds/qos.h"

namespace cograsp {
namespace dds {

/// Identifies one DataWriter (its GUID, as Fast DDS's instance handle bytes).
using WriterHandle = std::array<std::uint8_t, 16>;

/// Hexadecimal text of a writer handle, for logs.
std::string ToString(const WriterHandle& writer);

/// Why a reader considers a writer gone.
enum class WriterLossKind {
  /// The writer missed its liveliness lease (e.g. its process was killed).
  kLivelinessLost,
  /// The writer was unmatched (deleted, or its participant left or expired).
  kUnmatched,
};

/// Where and when a sample came from.
struct SampleMeta {
  /// The DataWriter that wrote it.
  WriterHandle writer{};
  /// Writer's clock when written.
  std::chrono::system_clock::time_point source_time;
  /// Reader's clock when received.
  std::chrono::system_clock::time_point reception_time;
  /// The writer's sequence number of the sample (increasing in write order).
  std::uint64_t sequence = 0;
};

namespace internal {

/// Converts a Fast DDS instance handle to a WriterHandle.
WriterHandle ToWriterHandle(const eprosima::fastrtps::rtps::InstanceHandle_t& handle);

/// Converts a Fast DDS time stamp to a system-clock time point.
std::chrono::system_clock::time_point ToTimePoint(const eprosima::fastrtps::rtps::Time_t& time);

/// Converts milliseconds to a Fast DDS duration.
eprosima::fastrtps::Duration_t ToDuration(std::chrono::milliseconds duration);

/// Waits on `waits` for at most `timeout` (negative counts as zero); true when
/// a condition of it is triggered, false on time-out. Throws std::logic_error
/// when another thread is already waiting on `waits` (Fast DDS allows one).
bool WaitOn(const eprosima::fastdds::dds::WaitSet& waits, std::chrono::milliseconds timeout);

/// A wait for a count of matched endpoints: a guard condition the listener
/// triggers at every match change, in a WaitSet with the participant's
/// interrupt condition. Waiters take turns (one Fast DDS wait at a time).
class MatchWait {
 public:
  /// Attaches the match condition and `core`'s interrupt condition.
  explicit MatchWait(const ParticipantCore& core);
  /// Detaches both.
  ~MatchWait();
  MatchWait(const MatchWait&) = delete;
  MatchWait& operator=(const MatchWait&) = delete;

  /// Sets the count (listener thread) and wakes the waiter.
  void Set(std::size_t count);
  /// The current count.
  std::size_t count() const { return count_.load(); }
  /// Waits until count() >= `wanted`, the participant is interrupted or
  /// `timeout` passes; true when count() >= `wanted`.
  bool WaitFor(std::size_t wanted, std::chrono::milliseconds timeout) const;

 private:
  const ParticipantCore& core_;
  std::atomic<std::size_t> count_{0};
  mutable eprosima::fastdds::dds::GuardCondition changed_;
  eprosima::fastdds::dds::WaitSet waits_;
  mutable std::timed_mutex turn_;  // held by the one thread waiting on waits_
};

/// A DataWriter on a shared topic, with its matched-reader count.
class WriterEndpoint : private eprosima::fastdds::dds::DataWriterListener {
 public:
  /// Creates the writer of `topic_name` (type `type`) with QoS `qos`; throws
  /// std::runtime_error naming the topic when Fast DDS refuses.
  WriterEndpoint(std::shared_ptr<ParticipantCore> core, const std::string& topic_name,
                 const eprosima::fastdds::dds::TypeSupport& type, const TopicQos& qos);
  /// Deletes the DataWriter, then releases the topic.
  ~WriterEndpoint() override;
  WriterEndpoint(const WriterEndpoint&) = delete;
  WriterEndpoint& operator=(const WriterEndpoint&) = delete;

  /// Writes one sample (a pointer to the generated type); false on failure.
  bool Write(void* sample);
  /// Number of readers currently matched.
  std::size_t matched_readers() const;
  /// Waits until at least `count` readers are matched; false on time-out or interrupt.
  bool WaitForReaders(std::size_t count, std::chrono::milliseconds timeout) const;
  /// Waits until every matched reader acknowledged every sample; false on time-out.
  bool WaitForAcknowledgments(std::chrono::milliseconds timeout);
  /// Topic name.
  const std::string& topic_name() const { return topic_name_; }
  /// The Fast DDS writer.
  eprosima::fastdds::dds::DataWriter& native() const { return *writer_; }

 private:
  void on_publication_matched(
      eprosima::fastdds::dds::DataWriter* writer,
      const eprosima::fastdds::dds::PublicationMatchedStatus& info) override;
  // Asserts liveliness every `period` until stop_asserting_.
  void AssertLiveliness(std::chrono::milliseconds period);

  std::shared_ptr<ParticipantCore> core_;
  std::string topic_name_;
  MatchWait matched_readers_;
  // Triggered by the destructor: ends the liveliness thread's waits.
  eprosima::fastdds::dds::GuardCondition stop_asserting_;
  eprosima::fastdds::dds::WaitSet liveliness_waits_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::thread liveliness_thread_;
};

/// A DataReader on a shared topic, with its matched-writer count. Samples stay
/// in the DataReader until taken; its StatusCondition is enabled for
/// DATA_AVAILABLE only, so it is triggered exactly while untaken data may be
/// there (every take resets it). A listener reports lost writers and counts
/// matches.
class ReaderEndpoint : private eprosima::fastdds::dds::DataReaderListener {
 public:
  /// Creates the reader of `topic_name` (type `type`) with QoS `qos`;
  /// `on_writer_lost` runs on Fast DDS threads from then on. Throws
  /// std::runtime_error naming the topic when Fast DDS refuses.
  ReaderEndpoint(std::shared_ptr<ParticipantCore> core, const std::string& topic_name,
                 const eprosima::fastdds::dds::TypeSupport& type, const TopicQos& qos,
                 std::function<void(WriterLossKind, const WriterHandle&)> on_writer_lost);
  /// Deletes the DataReader (no callback runs afterwards; Fast DDS drops its
  /// StatusCondition from every WaitSet still holding it), then releases the topic.
  ~ReaderEndpoint() override;
  ReaderEndpoint(const ReaderEndpoint&) = delete;
  ReaderEndpoint& operator=(const ReaderEndpoint&) = delete;

  /// Number of writers currently matched.
  std::size_t matched_writers() const;
  /// Waits until at least `count` writers are matched; false on time-out or interrupt.
  bool WaitForWriters(std::size_t count, std::chrono::milliseconds timeout) const;
  /// Number of times a writer on the topic offered QoS this reader cannot
  /// accept (e.g. a longer liveliness lease than requested): no match, no data.
  std::size_t incompatible_writers() const;
  /// Triggered while samples may be waiting to be taken (DATA_AVAILABLE).
  const eprosima::fastdds::dds::Condition& data_condition() const {
    return reader_->get_statuscondition();
  }
  /// The participant core.
  const ParticipantCore& core() const { return *core_; }
  /// Topic name.
  const std::string& topic_name() const { return topic_name_; }
  /// The Fast DDS reader.
  eprosima::fastdds::dds::DataReader& native() const { return *reader_; }

 private:
  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader* reader,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& info) override;
  void on_liveliness_changed(
      eprosima::fastdds::dds::DataReader* reader,
      const eprosima::fastdds::dds::LivelinessChangedStatus& status) override;
  void on_requested_incompatible_qos(
      eprosima::fastdds::dds::DataReader* reader,
      const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& status) override;

  std::shared_ptr<ParticipantCore> core_;
  std::string topic_name_;
  std::function<void(WriterLossKind, const WriterHandle&)> on_writer_lost_;
  MatchWait matched_writers_;
  std::atomic<std::size_t> incompatible_writers_{0};
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace internal
}  // namespace dds
}  // namespace cograsp
