#pragma once
/// @file
/// One wait for several readers: a Fast DDS WaitSet holding the readers'
/// conditions and the participant's interrupt condition.

#include <chrono>
#include <memory>
#include <optional>

#include <fastdds/dds/core/condition/WaitSet.hpp>

#include "cograsp/dds/endpoint.h"
#include "cograsp/dds/participant.h"
#include "cograsp/dds/reader.h"

namespace cograsp {
namespace dds {

/// Waits until an attached reader has samples (or writer losses) to take, the
/// participant is interrupted, or a time-out passes. The conditions are
/// level-triggered: Wait returns at once while an attached reader still has
/// untaken samples, so take everything (TakeAll) before waiting again; read
/// what to do from the readers, not from Wait's result. One thread waits on a
/// WaitSet at a time; give each waiting thread its own. Destroy it before the
/// readers it holds (if a reader goes first, Fast DDS drops that reader's
/// condition from the set and the rest keeps working).
class WaitSet {
 public:
  /// Holds `participant`'s interrupt condition: after Participant::Interrupt()
  /// (e.g. from a ShutdownSignal callback) every Wait returns at once.
  explicit WaitSet(const Participant& participant);
  /// Also holds the sample conditions of `readers` (see Attach).
  template <class... Readers>
  WaitSet(const Participant& participant, const Readers&... readers) : WaitSet(participant) {
    (Attach(readers), ...);
  }
  /// Detaches every condition still attached.
  ~WaitSet();
  WaitSet(const WaitSet&) = delete;
  WaitSet& operator=(const WaitSet&) = delete;

  /// Wakes when `reader` has samples to take.
  template <class T>
  void Attach(const Reader<T>& reader) {
    Attach(reader.sample_condition());
  }
  /// Wakes when `reader` has writer losses to take (TakeWriterLost); only for
  /// readers whose losses the waiting thread takes.
  template <class T>
  void AttachLosses(const Reader<T>& reader) {
    Attach(reader.loss_condition());
  }

  /// Waits up to `timeout` for a condition; true when one is triggered (data,
  /// a loss, the interrupt), false on time-out. A zero time-out only looks.
  bool Wait(std::chrono::milliseconds timeout) const;
  /// True once the participant was interrupted.
  bool interrupted() const { return core_->interrupted(); }

 private:
  void Attach(const eprosima::fastdds::dds::Condition& condition);

  std::shared_ptr<internal::ParticipantCore> core_;
  eprosima::fastdds::dds::WaitSet wait_set_;
};

/// Takes the oldest sample of `reader`, waiting on `waits` (which holds
/// `reader`) up to `timeout` for one; empty on time-out or interrupt. For a
/// WaitSet of one reader: a sample waiting on another of its readers would
/// end every wait at once.
template <class T>
std::optional<Sample<T>> TakeSampleWithin(WaitSet& waits, Reader<T>& reader,
                                          std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (auto sample = reader.TakeSample()) return sample;
    if (waits.interrupted()) return std::nullopt;
    const auto left =
        std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0 || !waits.Wait(left)) return reader.TakeSample();
  }
}

/// Data of TakeSampleWithin.
template <class T>
std::optional<T> TakeWithin(WaitSet& waits, Reader<T>& reader, std::chrono::milliseconds timeout) {
  std::optional<Sample<T>> sample = TakeSampleWithin(waits, reader, timeout);
  if (!sample) return std::nullopt;
  return std::move(sample->data);
}

}  // namespace dds
}  // namespace cograsp
