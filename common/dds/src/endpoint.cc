#include "cograsp/dds/endpoint.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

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

WriterEndpoint::WriterEndpoint(std::shared_ptr<ParticipantCore> core, const std::string& topic_name,
                               const fdds::TypeSupport& type, const TopicQos& qos)
    : core_(std::move(core)), topic_name_(topic_name), wait_state_(std::make_shared<WaitState>()) {
  fdds::Topic* topic = core_->AcquireTopic(topic_name_, type);
  writer_ = core_->publisher()->create_datawriter(topic, MakeWriterQos(*core_, qos), this,
                                                  fdds::StatusMask::publication_matched());
  if (writer_ == nullptr) {
    core_->ReleaseTopic(topic_name_);
    throw std::runtime_error("dds: cannot create a writer on topic " + topic_name_);
  }
  core_->AddWaitState(wait_state_);
  if (qos.liveliness_lease) {
    // 20 assertions per lease: over a lossy link a lease is only missed when 20
    // assertions in a row are lost (2^-20 at 50 % loss; with lease/4 it was
    // 1/16, and trials aborted at 50 % loss: tests/faults).
    const auto period = std::max(std::chrono::milliseconds(1), *qos.liveliness_lease / 20);
    liveliness_thread_ = std::thread([this, period] { AssertLiveliness(period); });
  }
}

WriterEndpoint::~WriterEndpoint() {
  if (liveliness_thread_.joinable()) {
    {
      std::lock_guard<std::mutex> lock(wait_state_->mutex);
      stop_asserting_ = true;
    }
    wait_state_->changed.notify_all();
    liveliness_thread_.join();
  }
  writer_->set_listener(nullptr);
  core_->publisher()->delete_datawriter(writer_);
  core_->ReleaseTopic(topic_name_);
}

bool WriterEndpoint::Write(void* sample) { return writer_->write(sample); }

std::size_t WriterEndpoint::matched_readers() const {
  std::lock_guard<std::mutex> lock(wait_state_->mutex);
  return matched_readers_;
}

bool WriterEndpoint::WaitForReaders(std::size_t count, std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(wait_state_->mutex);
  return WaitUntil(*wait_state_, lock, *core_, timeout, [&] { return matched_readers_ >= count; });
}

bool WriterEndpoint::WaitForAcknowledgments(std::chrono::milliseconds timeout) {
  return writer_->wait_for_acknowledgments(ToDuration(timeout)) == ReturnCode_t::RETCODE_OK;
}

void WriterEndpoint::AssertLiveliness(std::chrono::milliseconds period) {
  std::unique_lock<std::mutex> lock(wait_state_->mutex);
  while (!stop_asserting_) {
    lock.unlock();
    writer_->assert_liveliness();
    lock.lock();
    wait_state_->changed.wait_for(lock, period, [&] { return stop_asserting_; });
  }
}

void WriterEndpoint::on_publication_matched(fdds::DataWriter* /*writer*/,
                                            const fdds::PublicationMatchedStatus& info) {
  {
    std::lock_guard<std::mutex> lock(wait_state_->mutex);
    matched_readers_ = static_cast<std::size_t>(info.current_count);
  }
  wait_state_->changed.notify_all();
  core_->NotifyActivity();
}

ReaderEndpoint::ReaderEndpoint(std::shared_ptr<ParticipantCore> core, const std::string& topic_name,
                               const fdds::TypeSupport& type, const TopicQos& qos,
                               ReaderCallbacks callbacks)
    : core_(std::move(core)),
      topic_name_(topic_name),
      wait_state_(std::make_shared<WaitState>()),
      callbacks_(std::move(callbacks)) {
  fdds::Topic* topic = core_->AcquireTopic(topic_name_, type);
  fdds::StatusMask mask = fdds::StatusMask::data_available();
  mask << fdds::StatusMask::subscription_matched() << fdds::StatusMask::liveliness_changed()
       << fdds::StatusMask::requested_incompatible_qos();
  reader_ = core_->subscriber()->create_datareader(topic, MakeReaderQos(*core_, qos), this, mask);
  if (reader_ == nullptr) {
    core_->ReleaseTopic(topic_name_);
    throw std::runtime_error("dds: cannot create a reader on topic " + topic_name_);
  }
  core_->AddWaitState(wait_state_);
}

ReaderEndpoint::~ReaderEndpoint() {
  reader_->set_listener(nullptr);
  core_->subscriber()->delete_datareader(reader_);
  core_->ReleaseTopic(topic_name_);
}

std::size_t ReaderEndpoint::matched_writers() const {
  std::lock_guard<std::mutex> lock(wait_state_->mutex);
  return matched_writers_;
}

bool ReaderEndpoint::WaitForWriters(std::size_t count, std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(wait_state_->mutex);
  return WaitUntil(*wait_state_, lock, *core_, timeout, [&] { return matched_writers_ >= count; });
}

std::size_t ReaderEndpoint::incompatible_writers() const {
  std::lock_guard<std::mutex> lock(wait_state_->mutex);
  return incompatible_writers_;
}

void ReaderEndpoint::on_requested_incompatible_qos(
    fdds::DataReader* /*reader*/, const fdds::RequestedIncompatibleQosStatus& status) {
  {
    std::lock_guard<std::mutex> lock(wait_state_->mutex);
    incompatible_writers_ = static_cast<std::size_t>(status.total_count);
  }
  wait_state_->changed.notify_all();
  core_->NotifyActivity();
}

void ReaderEndpoint::on_data_available(fdds::DataReader* reader) {
  if (callbacks_.on_data) callbacks_.on_data(*reader);
  core_->NotifyActivity();
}

void ReaderEndpoint::on_subscription_matched(fdds::DataReader* /*reader*/,
                                             const fdds::SubscriptionMatchedStatus& info) {
  {
    std::lock_guard<std::mutex> lock(wait_state_->mutex);
    matched_writers_ = static_cast<std::size_t>(info.current_count);
  }
  wait_state_->changed.notify_all();
  if (info.current_count_change < 0 && callbacks_.on_writer_lost) {
    callbacks_.on_writer_lost(WriterLossKind::kUnmatched,
                              ToWriterHandle(info.last_publication_handle));
  }
  core_->NotifyActivity();
}

void ReaderEndpoint::on_liveliness_changed(fdds::DataReader* /*reader*/,
                                           const fdds::LivelinessChangedStatus& status) {
  if (status.not_alive_count_change > 0 && callbacks_.on_writer_lost) {
    callbacks_.on_writer_lost(WriterLossKind::kLivelinessLost,
                              ToWriterHandle(status.last_publication_handle));
  }
  core_->NotifyActivity();
}

}  // namespace internal
}  // namespace dds
}  // namespace cograsp
