#include "cograsp/dds/participant.h"

#include <stdexcept>

#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/log/Log.hpp>

namespace cograsp {
namespace dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

Transport ParseTransport(const std::string& text) {
  if (text == "default") return Transport::kDefault;
  if (text == "udp") return Transport::kUdp;
  throw std::invalid_argument("transport: expected \"default\" or \"udp\", got \"" + text + "\"");
}

std::string ToString(Transport transport) {
  return transport == Transport::kUdp ? "udp" : "default";
}

namespace {

// UDPv4 only; no shared memory. Intra-process delivery is a library-wide
// setting in Fast DDS 2.9, so a udp participant turns it off for the process.
void SelectUdpOnly(fdds::DomainParticipantQos& qos) {
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.clear();
  qos.transport().user_transports.push_back(
      std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  eprosima::fastrtps::LibrarySettingsAttributes library;
  library.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(library);
}

void CheckDomainId(int domain_id) {
  if (domain_id < 0 || domain_id > 232) {
    throw std::invalid_argument("domain id: expected 0..232, got " + std::to_string(domain_id));
  }
}

}  // namespace

namespace internal {

ParticipantCore::ParticipantCore(const ParticipantOptions& options) : options_(options) {
  CheckDomainId(options.domain_id);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  // Reads FASTRTPS_DEFAULT_PROFILES_FILE (once per process) so that the
  // default QoS below are the XML defaults; Fast DDS would otherwise load the
  // profiles only inside create_participant, after we copied the defaults.
  factory->load_profiles();
  fdds::DomainParticipantQos qos = factory->get_default_participant_qos();
  qos.name(options.name);
  if (options.transport == Transport::kUdp) SelectUdpOnly(qos);
  ApplySecurity(options.security, qos);
  // The listener only records remote writers' partitions (for
  // WriterPublishesAs); every other callback stays with the endpoints.
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(options.domain_id), qos,
                                             options.security.enabled() ? this : nullptr,
                                             fdds::StatusMask::none());
  if (participant_ == nullptr) {
    throw std::runtime_error(
        "dds: cannot create a participant on domain " + std::to_string(options.domain_id) +
        (options.security.enabled() ? " with enclave " + options.security.enclave +
                                          " of keystore " + options.security.keystore
                                    : std::string()));
  }
  fdds::PublisherQos publisher_qos = participant_->get_default_publisher_qos();
  fdds::SubscriberQos subscriber_qos = participant_->get_default_subscriber_qos();
  if (options.security.enabled()) {
    // Writers speak only as the enclave (its permissions allow no other
    // partition); readers hear every partition.
    publisher_qos.partition().clear();
    publisher_qos.partition().push_back(options.security.enclave.c_str());
    subscriber_qos.partition().clear();
    subscriber_qos.partition().push_back("*");
  }
  publisher_ = participant_->create_publisher(publisher_qos);
  subscriber_ = participant_->create_subscriber(subscriber_qos);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw std::runtime_error("dds: cannot create the publisher/subscriber");
  }
}

ParticipantCore::~ParticipantCore() {
  // Every Writer/Reader is gone (they hold this core), so only the publisher,
  // subscriber and any leftover topic remain.
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

void ParticipantCore::on_publisher_discovery(fdds::DomainParticipant* /*participant*/,
                                             eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) {
  using Status = eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERY_STATUS;
  const eprosima::fastrtps::rtps::InstanceHandle_t handle(info.info.guid());
  std::array<std::uint8_t, 16> writer{};
  for (std::size_t i = 0; i < writer.size(); ++i) writer[i] = handle.value[i];
  // A removed writer keeps its entry: its samples may still wait in a reader
  // and are checked when taken, after the writer has gone. Fast DDS reports a
  // writer here before it pairs it with our readers, so no sample of a writer
  // arrives before its entry.
  if (info.status == Status::REMOVED_WRITER) return;
  {
    std::vector<std::string> names;
    for (const std::string& name : info.info.m_qos.m_partition.names()) names.push_back(name);
    std::lock_guard<std::mutex> lock(writers_mutex_);
    writer_partitions_[writer] = std::move(names);
  }
  writers_changed_.notify_all();
}

namespace {

ParticipantKey KeyOf(const eprosima::fastrtps::rtps::GUID_t& guid) {
  ParticipantKey key{};
  for (std::size_t i = 0; i < key.size(); ++i) key[i] = guid.guidPrefix.value[i];
  return key;
}

}  // namespace

void ParticipantCore::on_participant_discovery(
    fdds::DomainParticipant* /*participant*/,
    eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) {
  using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERY_STATUS;
  const ParticipantKey key = KeyOf(info.info.m_guid);
  std::lock_guard<std::mutex> lock(handshakes_mutex_);
  switch (info.status) {
    case Status::DISCOVERED_PARTICIPANT:
      handshakes_.Discovered(key, info.info.m_participantName.to_string(),
                             HandshakeTable::Clock::now());
      break;
    case Status::REMOVED_PARTICIPANT:
    case Status::DROPPED_PARTICIPANT:
      handshakes_.Removed(key);
      break;
    default:
      break;
  }
}

void ParticipantCore::onParticipantAuthentication(
    fdds::DomainParticipant* /*participant*/,
    eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) {
  using Status = eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::AUTHENTICATION_STATUS;
  const ParticipantKey key = KeyOf(info.guid);
  std::lock_guard<std::mutex> lock(handshakes_mutex_);
  if (info.status == Status::AUTHORIZED_PARTICIPANT) {
    handshakes_.Authorized(key);
  } else {
    handshakes_.Refused(key);
  }
}

std::vector<std::string> ParticipantCore::StalledHandshakes(std::chrono::milliseconds age,
                                                            const std::string& prefix) const {
  if (!secure()) return {};
  std::lock_guard<std::mutex> lock(handshakes_mutex_);
  return handshakes_.Stalled(HandshakeTable::Clock::now(), age, prefix);
}

bool ParticipantCore::WriterPublishesAs(const std::array<std::uint8_t, 16>& writer,
                                        const std::string& id,
                                        std::chrono::milliseconds timeout) const {
  if (!secure()) return true;
  // A writer of this participant speaks as its enclave.
  const eprosima::fastrtps::rtps::GuidPrefix_t& own = participant_->guid().guidPrefix;
  bool local = true;
  for (std::size_t i = 0; i < own.size; ++i) local = local && writer[i] == own.value[i];
  if (local) return id == options_.security.enclave;
  std::unique_lock<std::mutex> lock(writers_mutex_);
  writers_changed_.wait_for(lock, timeout,
                            [&] { return writer_partitions_.count(writer) > 0 || interrupted(); });
  auto it = writer_partitions_.find(writer);
  if (it == writer_partitions_.end()) return false;
  // Exactly one partition, the claimed id: a wildcard partition would be
  // refused by the permissions, but say so here too.
  return it->second.size() == 1 && it->second.front() == id;
}

fdds::Topic* ParticipantCore::AcquireTopic(const std::string& name, const fdds::TypeSupport& type) {
  std::lock_guard<std::mutex> lock(topics_mutex_);
  TopicUse& use = topics_[name];
  if (use.topic == nullptr) {
    if (participant_->find_type(type.get_type_name()).empty() &&
        type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      topics_.erase(name);
      throw std::runtime_error("dds: cannot register type " + type.get_type_name());
    }
    use.topic = participant_->create_topic(name, type.get_type_name(),
                                           participant_->get_default_topic_qos());
    if (use.topic == nullptr) {
      topics_.erase(name);
      throw std::runtime_error("dds: cannot create topic " + name + " of type " +
                               type.get_type_name());
    }
  } else if (use.topic->get_type_name() != type.get_type_name()) {
    throw std::runtime_error("dds: topic " + name + " has type " + use.topic->get_type_name() +
                             ", not " + type.get_type_name());
  }
  ++use.uses;
  return use.topic;
}

void ParticipantCore::ReleaseTopic(const std::string& name) {
  std::lock_guard<std::mutex> lock(topics_mutex_);
  auto it = topics_.find(name);
  if (it == topics_.end()) return;
  if (--it->second.uses > 0) return;
  participant_->delete_topic(it->second.topic);
  topics_.erase(it);
}

void ParticipantCore::Interrupt() {
  interrupt_.set_trigger_value(true);
  // WriterPublishesAs waits on a condition variable for discovery data.
  { std::lock_guard<std::mutex> lock(writers_mutex_); }
  writers_changed_.notify_all();
}

}  // namespace internal

Participant::Participant(const ParticipantOptions& options)
    : core_(std::make_shared<internal::ParticipantCore>(options)) {}

void ExitProcess(int code) {
  std::cout.flush();
  std::cerr.flush();
  eprosima::fastdds::dds::Log::Flush();
  std::_Exit(code);
}

}  // namespace dds
}  // namespace cograsp
