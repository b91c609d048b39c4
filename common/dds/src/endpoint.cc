#include "cograsp/dds/endpoint.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include <fastdds/dds/core/condition/StatusCondition.hpp>

namespace cograsp {
namespace dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

std::string ToString(const WriterHandle& writer) {
  std::string text;
  char byte[3];
  for (std::uint8_t value : writer) {
    std::snprintf(byte, sizeof(byte), "%02x", value);
    text += byte;
  }
  return text;
}

namespace internal {

WriterHandle ToWriterHandle(const eprosima::fastrtps::rtps::InstanceHandle_t& handle) {
  WriterHandle writer{};
  for (std::size_t i = 0; i < writer.size(); ++i) writer[i] = handle.value[i];
  return writer;
}

std::chrono::system_clock::time_point ToTimePoint(const eprosima::fastrtps::rtps::Time_t& time) {
  return std::chrono::system_clock::time_point(
      std::chrono::duration_cast<std::chrono::system_clock::duration>(
          std::chrono::nanoseconds(time.to_ns())));
}

eprosima::fastrtps::Duration_t ToDuration(std::chrono::milliseconds duration) {
  const auto count = duration.count();
  return eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(count / 1000),
                                        static_cast<std::uint32_t>((count % 1000) * 1000000));
}

bool WaitOn(const fdds::WaitSet& waits, std::chrono::milliseconds timeout) {
  fdds::ConditionSeq active;
  const ReturnCode_t code =
      waits.wait(active, ToDuration(std::max(timeout, std::chrono::milliseconds(0))));
  if (code == ReturnCode_t::RETCODE_PRECONDITION_NOT_MET) {
    throw std::logic_error("dds: two threads wait on one WaitSet");
  }
  return code == ReturnCode_t::RETCODE_OK;
}

MatchWait::MatchWait(const ParticipantCore& core) : core_(core) {
  waits_.attach_condition(changed_);
  waits_.attach_condition(core_.interrupt_condition());
}

MatchWait::~MatchWait() {
  waits_.detach_condition(core_.interrupt_condition());
  waits_.detach_condition(changed_);
}

void MatchWait::Set(std::size_t count) {
  count_.store(count);
  changed_.set_trigger_value(true);
}

bool MatchWait::WaitFor(std::size_t wanted, std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::unique_lock<std::timed_mutex> turn(turn_, std::defer_lock);
  if (!turn.try_lock_until(deadline)) return count() >= wanted;
  for (;;) {
    // Reset, then look: a change after the look triggers the condition again
    // and ends the wait below.
    changed_.set_trigger_value(false);
    if (count() >= wanted) return true;
    if (core_.interrupted()) return false;
    const auto left =
        std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0 || !WaitOn(waits_, left)) return count() >= wanted;
  }
}

WriterEndpoint::WriterEndpoint(std::shared_ptr<ParticipantCore> core, const std::string& topic_name,
                               const fdds::TypeSupport& type, const TopicQos& qos)
    : core_(std::move(core)), topic_name_(topic_name), matched_readers_(*core_) {
  fdds::Topic* topic = core_->AcquireTopic(topic_name_, type);
  writer_ = core_->publisher()->create_datawriter(topic, MakeWriterQos(*core_, qos), this,
                                                  fdds::StatusMask::publication_matched());
  if (writer_ == nullptr) {
    core_->ReleaseTopic(topic_name_);
    throw std::runtime_error("dds: cannot create a writer on topic " + topic_name_);
  }
  if (qos.liveliness_lease) {
    // 20 assertions per lease: over a lossy link a lease is only missed when 20
    // assertions in a row are lost (2^-20 at 50 % loss; with lease/4 it was
    // 1/16, and trials aborted at 50 % loss: tests/faults).
    const auto period = std::max(std::chrono::milliseconds(1), *qos.liveliness_lease / 20);
    liveliness_waits_.attach_condition(stop_asserting_);
    liveliness_thread_ = std::thread([this, period] { AssertLiveliness(period); });
  }
}

WriterEndpoint::~WriterEndpoint() {
  if (liveliness_thread_.joinable()) {
    stop_asserting_.set_trigger_value(true);
    liveliness_thread_.join();
    liveliness_waits_.detach_condition(stop_asserting_);
  }
  writer_->set_listener(nullptr);
  core_->publisher()->delete_datawriter(writer_);
  core_->ReleaseTopic(topic_name_);
}

bool WriterEndpoint::Write(void* sample) { return writer_->write(sample); }

std::size_t WriterEndpoint::matched_readers() const { return matched_readers_.count(); }

bool WriterEndpoint::WaitForReaders(std::size_t count, std::chrono::milliseconds timeout) const {
  return matched_readers_.WaitFor(count, timeout);
}

bool WriterEndpoint::WaitForAcknowledgments(std::chrono::milliseconds timeout) {
  return writer_->wait_for_acknowledgments(ToDuration(timeout)) == ReturnCode_t::RETCODE_OK;
}

void WriterEndpoint::AssertLiveliness(std::chrono::milliseconds period) {
  // Each wait ends after `period` or when the destructor triggers the stop.
  do {
    writer_->assert_liveliness();
  } while (!WaitOn(liveliness_waits_, period));
}

void WriterEndpoint::on_publication_matched(fdds::DataWriter* /*writer*/,
                                            const fdds::PublicationMatchedStatus& info) {
  matched_readers_.Set(static_cast<std::size_t>(info.current_count));
}

ReaderEndpoint::ReaderEndpoint(
    std::shared_ptr<ParticipantCore> core, const std::string& topic_name,
    const fdds::TypeSupport& type, const TopicQos& qos,
    std::function<void(WriterLossKind, const WriterHandle&)> on_writer_lost)
    : core_(std::move(core)),
      topic_name_(topic_name),
      on_writer_lost_(std::move(on_writer_lost)),
      matched_writers_(*core_) {
  fdds::Topic* topic = core_->AcquireTopic(topic_name_, type);
  // Data is not the listener's: it waits in the DataReader until taken.
  fdds::StatusMask mask = fdds::StatusMask::subscription_matched();
  mask << fdds::StatusMask::liveliness_changed() << fdds::StatusMask::requested_incompatible_qos();
  reader_ = core_->subscriber()->create_datareader(topic, MakeReaderQos(*core_, qos), this, mask);
  if (reader_ == nullptr) {
    core_->ReleaseTopic(topic_name_);
    throw std::runtime_error("dds: cannot create a reader on topic " + topic_name_);
  }
  reader_->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
}

ReaderEndpoint::~ReaderEndpoint() {
  reader_->set_listener(nullptr);
  core_->subscriber()->delete_datareader(reader_);
  core_->ReleaseTopic(topic_name_);
}

std::size_t ReaderEndpoint::matched_writers() const { return matched_writers_.count(); }

bool ReaderEndpoint::WaitForWriters(std::size_t count, std::chrono::milliseconds timeout) const {
  return matched_writers_.WaitFor(count, timeout);
}

std::size_t ReaderEndpoint::incompatible_writers() const { return incompatible_writers_.load(); }

void ReaderEndpoint::on_requested_incompatible_qos(
    fdds::DataReader* /*reader*/, const fdds::RequestedIncompatibleQosStatus& status) {
  incompatible_writers_.store(static_cast<std::size_t>(status.total_count));
}

void ReaderEndpoint::on_subscription_matched(fdds::DataReader* /*reader*/,
                                             const fdds::SubscriptionMatchedStatus& info) {
  matched_writers_.Set(static_cast<std::size_t>(info.current_count));
  if (info.current_count_change < 0 && on_writer_lost_) {
    on_writer_lost_(WriterLossKind::kUnmatched, ToWriterHandle(info.last_publication_handle));
  }
}

void ReaderEndpoint::on_liveliness_changed(fdds::DataReader* /*reader*/,
                                           const fdds::LivelinessChangedStatus& status) {
  if (status.not_alive_count_change > 0 && on_writer_lost_) {
    on_writer_lost_(WriterLossKind::kLivelinessLost,
                    ToWriterHandle(status.last_publication_handle));
  }
}

}  // namespace internal
}  // namespace dds
}  // namespace cograsp
