#pragma once
/// @file
/// Typed DataReader owning its DDS entity; takes never wait (a WaitSet does).

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/core/condition/GuardCondition.hpp>

#include "cograsp/dds/endpoint.h"
#include "cograsp/dds/participant.h"
#include "cograsp/dds/qos.h"
#include "cograsp/dds/topics.h"

namespace cograsp {
namespace dds {

/// One received sample and where it came from.
template <class T>
struct Sample {
  /// The message.
  T data;
  /// Writer and time stamps.
  SampleMeta meta;
};

/// A writer a reader lost, with the last sample it received from that writer
/// (e.g. the AgentStatus naming the agent), if any.
template <class T>
struct WriterLost {
  /// Liveliness lost or unmatched.
  WriterLossKind kind = WriterLossKind::kUnmatched;
  /// The lost writer.
  WriterHandle writer{};
  /// Last valid sample received from that writer; empty if none arrived.
  std::optional<T> last_sample;
};

/// Receives samples of message type `T` on one topic. Samples wait in the
/// DataReader until a Take function takes them; no Take waits. To wait, hold
/// the reader in a WaitSet (waitset.h): sample_condition() is triggered while
/// samples may be untaken, loss_condition() while writer losses are queued.
/// Writer losses (liveliness lost, unmatched) are queued by a listener and
/// counted. Owns its DataReader and one use of the shared topic.
template <class T>
class Reader {
 public:
  /// Reader of `topic_name` with QoS `qos` (e.g. StatusQos(lease)).
  Reader(Participant& participant, const std::string& topic_name, const TopicQos& qos)
      : endpoint_(
            participant.core(), topic_name,
            eprosima::fastdds::dds::TypeSupport(new typename MessageTraits<T>::PubSubType()), qos,
            [this](WriterLossKind kind, const WriterHandle& writer) { RecordLoss(kind, writer); }) {
  }
  /// Reader of T's default topic (MessageTraits<T>::kTopic).
  Reader(Participant& participant, const TopicQos& qos)
      : Reader(participant, MessageTraits<T>::kTopic, qos) {}

  /// Takes one untaken sample, if any (never waits): samples of one instance
  /// (key) in order of arrival; across instances in Fast DDS's instance order.
  std::optional<Sample<T>> TakeSample() {
    std::vector<Sample<T>> one;
    while (one.empty()) {
      if (!TakeBatch(1, &one)) return std::nullopt;
    }
    return std::move(one.front());
  }
  /// Data of TakeSample.
  std::optional<T> Take() {
    std::optional<Sample<T>> sample = TakeSample();
    if (!sample) return std::nullopt;
    return std::move(sample->data);
  }
  /// Takes every untaken sample (never waits): each writer's samples in the
  /// order written, across instances too; writers one after another.
  /// Afterwards sample_condition() is reset until the next sample arrives.
  std::vector<Sample<T>> TakeAll() {
    std::vector<Sample<T>> all;
    while (TakeBatch(eprosima::fastdds::dds::LENGTH_UNLIMITED, &all)) {
    }
    // A take returns the samples instance by instance. Reception times do not
    // order them: a sample resent after a loss arrives after later ones.
    std::stable_sort(all.begin(), all.end(), [](const Sample<T>& a, const Sample<T>& b) {
      return a.meta.writer != b.meta.writer ? a.meta.writer < b.meta.writer
                                            : a.meta.sequence < b.meta.sequence;
    });
    return all;
  }

  /// Pops the oldest writer loss, if any (never waits). Its last_sample is
  /// the last sample of that writer a Take function returned so far.
  std::optional<WriterLost<T>> TakeWriterLost() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (losses_.empty()) {
      losses_pending_.set_trigger_value(false);
      return std::nullopt;
    }
    WriterLost<T> loss = std::move(losses_.front());
    losses_.pop_front();
    if (losses_.empty()) losses_pending_.set_trigger_value(false);
    loss.last_sample = LastSampleOf(loss.writer);
    return loss;
  }
  /// Number of liveliness losses seen since creation.
  std::size_t liveliness_lost_count() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return liveliness_lost_count_;
  }
  /// Also calls `callback` on the Fast DDS thread for every writer loss (keep
  /// it short; do not block in it), with the last sample of that writer taken
  /// so far. Replaces any previous callback.
  void OnWriterLost(std::function<void(const WriterLost<T>&)> callback) {
    std::lock_guard<std::mutex> lock(mutex_);
    on_writer_lost_ = std::move(callback);
  }

  /// Triggered while samples may be untaken (the DataReader's StatusCondition,
  /// enabled for DATA_AVAILABLE; every take resets it).
  const eprosima::fastdds::dds::Condition& sample_condition() const {
    return endpoint_.data_condition();
  }
  /// Triggered while writer losses wait in TakeWriterLost.
  const eprosima::fastdds::dds::Condition& loss_condition() const { return losses_pending_; }

  /// Number of writers currently matched.
  std::size_t matched_writers() const { return endpoint_.matched_writers(); }
  /// Waits until at least `count` writers are matched; false on time-out or interrupt.
  [[nodiscard]] bool WaitForWriters(std::size_t count, std::chrono::milliseconds timeout) const {
    return endpoint_.WaitForWriters(count, timeout);
  }
  /// Number of times a writer offered QoS this reader cannot accept (e.g. a
  /// status writer with a longer lease than this reader requests): such a
  /// writer never matches, so check this when a wait for writers times out.
  std::size_t incompatible_writers() const { return endpoint_.incompatible_writers(); }
  /// Topic name.
  const std::string& topic_name() const { return endpoint_.topic_name(); }
  /// The Fast DDS reader (for inspection).
  eprosima::fastdds::dds::DataReader& native() const { return endpoint_.native(); }

 private:
  // Takes up to `max` samples in one loan and appends the valid, authentic
  // ones to `out`; false when there was nothing to take. Every take resets
  // DATA_AVAILABLE under the DataReader's lock, and an arrival sets it again
  // afterwards, so a sample arriving after the last take always ends the next
  // wait (no lost wake-up).
  bool TakeBatch(std::int32_t max, std::vector<Sample<T>>* out) {
    eprosima::fastdds::dds::LoanableSequence<T> data;
    eprosima::fastdds::dds::SampleInfoSeq infos;
    eprosima::fastdds::dds::DataReader& reader = native();
    if (reader.take(data, infos, max) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      return false;
    }
    for (eprosima::fastdds::dds::LoanableCollection::size_type i = 0; i < infos.length(); ++i) {
      const eprosima::fastdds::dds::SampleInfo& info = infos[i];
      if (!info.valid_data) continue;
      Sample<T> sample;
      sample.data = std::move(data[i]);
      sample.meta.writer = internal::ToWriterHandle(info.publication_handle);
      sample.meta.source_time = internal::ToTimePoint(info.source_timestamp);
      sample.meta.reception_time = internal::ToTimePoint(info.reception_timestamp);
      sample.meta.sequence = info.sample_identity.sequence_number().to64long();
      if (!SenderAuthentic(sample)) continue;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        last_sample_of_writer_[sample.meta.writer] = sample.data;
      }
      out->push_back(std::move(sample));
    }
    reader.return_loan(data, infos);
    return true;
  }

  // With DDS Security: true when the sample's writer publishes in the
  // partition of the identity the sample claims (MessageTraits<T>::Sender);
  // otherwise logs one line and the sample is dropped.
  bool SenderAuthentic(const Sample<T>& sample) const {
    const internal::ParticipantCore& core = endpoint_.core();
    if (!core.secure()) return true;
    const std::string sender = MessageTraits<T>::Sender(sample.data);
    if (core.WriterPublishesAs(sample.meta.writer, sender, std::chrono::milliseconds(200))) return true;
    std::cerr << "dds: " << endpoint_.topic_name() << ": dropped a sample claiming sender '"
              << sender.substr(0, 64) << "' from writer " << ToString(sample.meta.writer)
              << ", which is not authorised to publish as it" << std::endl;
    return false;
  }

  // With mutex_ held.
  std::optional<T> LastSampleOf(const WriterHandle& writer) const {
    auto last = last_sample_of_writer_.find(writer);
    if (last == last_sample_of_writer_.end()) return std::nullopt;
    return last->second;
  }

  // Fast DDS thread: queues a writer loss and runs the user callback.
  void RecordLoss(WriterLossKind kind, const WriterHandle& writer) {
    WriterLost<T> loss;
    loss.kind = kind;
    loss.writer = writer;
    std::function<void(const WriterLost<T>&)> callback;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (kind == WriterLossKind::kLivelinessLost) ++liveliness_lost_count_;
      losses_.push_back(loss);
      losses_pending_.set_trigger_value(true);
      callback = on_writer_lost_;
      if (callback) loss.last_sample = LastSampleOf(writer);
    }
    if (callback) callback(loss);
  }

  // Guards the loss queue and the last samples; declared before endpoint_ so
  // that they outlive the DataReader (whose listener uses them).
  mutable std::mutex mutex_;
  std::deque<WriterLost<T>> losses_;
  std::map<WriterHandle, T> last_sample_of_writer_;
  std::size_t liveliness_lost_count_ = 0;
  std::function<void(const WriterLost<T>&)> on_writer_lost_;
  eprosima::fastdds::dds::GuardCondition losses_pending_;
  internal::ReaderEndpoint endpoint_;
};

}  // namespace dds
}  // namespace cograsp
