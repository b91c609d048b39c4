#pragma once
/// @file
/// Typed DataReader owning its DDS entity, with time-limited waits.

#include <chrono>
#include <cstddef>
#include <deque>
#include <functional>
#include <iostream>
#include <iterator>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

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

/// Receives samples of message type `T` on one topic. A listener takes every
/// sample as it arrives into a queue; the Take functions pop from it, each
/// waiting at most its time-out (and returning at once once the participant is
/// interrupted). Writer losses (liveliness lost, unmatched) are queued and
/// counted too. Owns its DataReader and one use of the shared topic.
template <class T>
class Reader {
 public:
  /// Reader of `topic_name` with QoS `qos` (e.g. StatusQos(lease)).
  Reader(Participant& participant, const std::string& topic_name, const TopicQos& qos)
      : endpoint_(participant.core(), topic_name,
                  eprosima::fastdds::dds::TypeSupport(new typename MessageTraits<T>::PubSubType()),
                  qos, MakeCallbacks()) {}
  /// Reader of T's default topic (MessageTraits<T>::kTopic).
  Reader(Participant& participant, const TopicQos& qos)
      : Reader(participant, MessageTraits<T>::kTopic, qos) {}

  /// Pops the oldest sample, waiting up to `timeout`; empty on time-out or interrupt.
  std::optional<Sample<T>> TakeSample(std::chrono::milliseconds timeout) {
    return TakeSampleIf([](const T&) { return true; }, timeout);
  }
  /// Data of TakeSample.
  std::optional<T> Take(std::chrono::milliseconds timeout) {
    return DataOf(TakeSample(timeout));
  }
  /// Pops the oldest sample for which `accept(sample)` holds, waiting up to
  /// `timeout` for one to arrive; other samples stay queued in order.
  std::optional<Sample<T>> TakeSampleIf(const std::function<bool(const T&)>& accept,
                                        std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(state().mutex);
    auto found = samples_.end();
    auto find = [&] {
      found = FindIf(accept);
      return found != samples_.end();
    };
    if (!internal::WaitUntil(state(), lock, endpoint_.core(), timeout, find)) return std::nullopt;
    Sample<T> sample = std::move(*found);
    samples_.erase(found);
    return sample;
  }
  /// Data of TakeSampleIf.
  std::optional<T> TakeIf(const std::function<bool(const T&)>& accept,
                          std::chrono::milliseconds timeout) {
    return DataOf(TakeSampleIf(accept, timeout));
  }
  /// Pops every queued sample without waiting.
  std::vector<Sample<T>> TakeAll() {
    std::lock_guard<std::mutex> lock(state().mutex);
    std::vector<Sample<T>> all(std::make_move_iterator(samples_.begin()),
                               std::make_move_iterator(samples_.end()));
    samples_.clear();
    return all;
  }
  /// Number of queued samples.
  std::size_t pending() const {
    std::lock_guard<std::mutex> lock(state().mutex);
    return samples_.size();
  }

  /// Pops the oldest writer loss, waiting up to `timeout`; empty on time-out or interrupt.
  std::optional<WriterLost<T>> TakeWriterLost(std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(state().mutex);
    if (!internal::WaitUntil(state(), lock, endpoint_.core(), timeout,
                             [&] { return !losses_.empty(); })) {
      return std::nullopt;
    }
    WriterLost<T> loss = std::move(losses_.front());
    losses_.pop_front();
    return loss;
  }
  /// Number of liveliness losses seen since creation.
  std::size_t liveliness_lost_count() const {
    std::lock_guard<std::mutex> lock(state().mutex);
    return liveliness_lost_count_;
  }
  /// Also calls `callback` on the Fast DDS thread for every writer loss (keep
  /// it short; do not block in it). Replaces any previous callback.
  void OnWriterLost(std::function<void(const WriterLost<T>&)> callback) {
    std::lock_guard<std::mutex> lock(state().mutex);
    on_writer_lost_ = std::move(callback);
  }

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
  static std::optional<T> DataOf(std::optional<Sample<T>> sample) {
    if (!sample) return std::nullopt;
    return std::move(sample->data);
  }

  internal::WaitState& state() const { return endpoint_.wait_state(); }

  typename std::deque<Sample<T>>::iterator FindIf(const std::function<bool(const T&)>& accept) {
    for (auto it = samples_.begin(); it != samples_.end(); ++it) {
      if (accept(it->data)) return it;
    }
    return samples_.end();
  }

  internal::ReaderCallbacks MakeCallbacks() {
    internal::ReaderCallbacks callbacks;
    callbacks.on_data = [this](eprosima::fastdds::dds::DataReader& reader) { TakeFrom(reader); };
    callbacks.on_writer_lost = [this](WriterLossKind kind, const WriterHandle& writer) {
      RecordLoss(kind, writer);
    };
    return callbacks;
  }

  // Fast DDS thread: moves every valid sample into the queue.
  void TakeFrom(eprosima::fastdds::dds::DataReader& reader) {
    Sample<T> sample;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader.take_next_sample(&sample.data, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      sample.meta.writer = internal::ToWriterHandle(info.publication_handle);
      if (!SenderAuthentic(sample)) {
        sample = Sample<T>();
        continue;
      }
      sample.meta.source_time = internal::ToTimePoint(info.source_timestamp);
      sample.meta.reception_time = internal::ToTimePoint(info.reception_timestamp);
      {
        std::lock_guard<std::mutex> lock(state().mutex);
        last_sample_of_writer_[sample.meta.writer] = sample.data;
        samples_.push_back(std::move(sample));
      }
      state().changed.notify_all();
      sample = Sample<T>();
    }
  }

  // With DDS Security: true when the sample's writer publishes in the
  // partition of the identity the sample claims (MessageTraits<T>::Sender);
  // otherwise logs one line and the sample is dropped.
  bool SenderAuthentic(const Sample<T>& sample) const {
    const internal::ParticipantCore& core = endpoint_.core();
    if (!core.secure()) return true;
    const std::string sender = MessageTraits<T>::Sender(sample.data);
    if (core.WriterPublishesAs(sample.meta.writer, sender, std::chrono::seconds(2))) return true;
    std::cerr << "dds: " << endpoint_.topic_name() << ": dropped a sample claiming sender '"
              << sender.substr(0, 64) << "' from writer " << ToString(sample.meta.writer)
              << ", which is not authorised to publish as it" << std::endl;
    return false;
  }

  // Fast DDS thread: queues a writer loss and runs the user callback.
  void RecordLoss(WriterLossKind kind, const WriterHandle& writer) {
    WriterLost<T> loss;
    loss.kind = kind;
    loss.writer = writer;
    std::function<void(const WriterLost<T>&)> callback;
    {
      std::lock_guard<std::mutex> lock(state().mutex);
      auto last = last_sample_of_writer_.find(writer);
      if (last != last_sample_of_writer_.end()) loss.last_sample = last->second;
      if (kind == WriterLossKind::kLivelinessLost) ++liveliness_lost_count_;
      losses_.push_back(loss);
      callback = on_writer_lost_;
    }
    state().changed.notify_all();
    if (callback) callback(loss);
  }

  // Typed state, guarded by state().mutex; declared before endpoint_ so that it
  // outlives the DataReader (whose callbacks use it).
  std::deque<Sample<T>> samples_;
  std::deque<WriterLost<T>> losses_;
  std::map<WriterHandle, T> last_sample_of_writer_;
  std::size_t liveliness_lost_count_ = 0;
  std::function<void(const WriterLost<T>&)> on_writer_lost_;
  internal::ReaderEndpoint endpoint_;
};

}  // namespace dds
}  // namespace cograsp
