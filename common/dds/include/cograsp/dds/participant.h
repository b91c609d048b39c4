#pragma once
/// @file
/// A DDS domain participant that owns every entity it creates.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <array>

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "cograsp/dds/handshakes.h"
#include "cograsp/dds/security.h"

namespace cograsp {
namespace dds {

/// Which transports a participant uses.
enum class Transport {
  /// Fast DDS defaults (UDPv4 + shared memory, data-sharing where possible), or
  /// whatever an XML profile loaded through FASTRTPS_DEFAULT_PROFILES_FILE says.
  kDefault,
  /// UDPv4 only: builtin transports off, data-sharing off on every writer and
  /// reader, intra-process delivery off for the whole process, so that all
  /// traffic crosses the network stack (DESIGN section 8).
  kUdp,
};

/// Parses "default" or "udp"; throws std::invalid_argument naming the value.
Transport ParseTransport(const std::string& text);

/// "default" or "udp".
std::string ToString(Transport transport);

/// How to build a Participant.
struct ParticipantOptions {
  /// DDS domain id (0..232).
  int domain_id = 0;
  /// Transport selection.
  Transport transport = Transport::kDefault;
  /// Participant name announced in discovery (e.g. "cograsp-agent-a1").
  std::string name = "cograsp";
  /// DDS Security: keystore and enclave (off by default; a program's main
  /// sets the process default with SetDefaultSecurity). With security on, the
  /// publisher's partition is the enclave name and the subscriber's is "*".
  SecurityOptions security = DefaultSecurity();
};

namespace internal {

/// The participant's entities, shared by the Participant and its endpoints so
/// that the DomainParticipant outlives every Writer and Reader made from it.
class ParticipantCore : private eprosima::fastdds::dds::DomainParticipantListener {
 public:
  /// Creates the DomainParticipant, one Publisher and one Subscriber; throws
  /// std::runtime_error when Fast DDS refuses.
  explicit ParticipantCore(const ParticipantOptions& options);
  /// Deletes the Publisher, Subscriber, topics, then the DomainParticipant.
  ~ParticipantCore() override;
  ParticipantCore(const ParticipantCore&) = delete;
  ParticipantCore& operator=(const ParticipantCore&) = delete;

  /// Registers `type` (once per type name) and returns the topic `name`,
  /// creating it on first use; every call must be paired with ReleaseTopic.
  eprosima::fastdds::dds::Topic* AcquireTopic(const std::string& name,
                                              const eprosima::fastdds::dds::TypeSupport& type);
  /// Drops one use of topic `name`; deletes it when unused.
  void ReleaseTopic(const std::string& name);

  /// Triggers the interrupt condition: every WaitSet of this participant
  /// (they all hold it) wakes, and from then on returns at once.
  void Interrupt();
  /// True once Interrupt() was called.
  bool interrupted() const { return interrupt_.get_trigger_value(); }
  /// The guard condition Interrupt() triggers; every wait of this participant's
  /// endpoints and WaitSets holds it.
  const eprosima::fastdds::dds::GuardCondition& interrupt_condition() const { return interrupt_; }

  /// True when this participant runs DDS Security.
  bool secure() const { return options_.security.enabled(); }
  /// With security on: whether the remote writer `writer` (GUID bytes, as in
  /// SampleInfo::publication_handle) publishes in partition `id`, i.e. whether
  /// its participant's permissions let it speak as `id`. Waits up to `timeout`
  /// for the writer's discovery data when a sample overtook it. True when
  /// security is off.
  bool WriterPublishesAs(const std::array<std::uint8_t, 16>& writer, const std::string& id,
                         std::chrono::milliseconds timeout) const;

  /// With security on: the announced names (starting with @p prefix) of the
  /// remote participants discovered at least @p age ago whose handshake has
  /// neither succeeded nor been refused. Empty when security is off.
  std::vector<std::string> StalledHandshakes(std::chrono::milliseconds age,
                                             const std::string& prefix) const;

  /// The options this participant was made with.
  const ParticipantOptions& options() const { return options_; }
  /// The Fast DDS participant.
  eprosima::fastdds::dds::DomainParticipant* participant() const { return participant_; }
  /// The one publisher of this participant.
  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  /// The one subscriber of this participant.
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }

 private:
  struct TopicUse {
    eprosima::fastdds::dds::Topic* topic = nullptr;
    int uses = 0;
  };

  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void onParticipantAuthentication(
      eprosima::fastdds::dds::DomainParticipant* participant,
      eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;

  ParticipantOptions options_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex topics_mutex_;
  std::map<std::string, TopicUse> topics_;
  eprosima::fastdds::dds::GuardCondition interrupt_;
  mutable std::mutex writers_mutex_;
  mutable std::condition_variable writers_changed_;
  // Partitions of every remote writer discovered, kept after it leaves
  // (guarded by writers_mutex_).
  std::map<std::array<std::uint8_t, 16>, std::vector<std::string>> writer_partitions_;
  mutable std::mutex handshakes_mutex_;
  HandshakeTable handshakes_;  // guarded by handshakes_mutex_
};

}  // namespace internal

/// One DDS domain participant with one Publisher and one Subscriber. Writers
/// and Readers made from it share topics by name. Destruction deletes every
/// contained entity and then the participant (once the last Writer/Reader made
/// from it is gone too: they keep the entities alive, never dangling).
class Participant {
 public:
  /// Joins domain `options.domain_id` with the chosen transport. Starts from
  /// the factory's default participant QoS, so an XML default profile applies.
  explicit Participant(const ParticipantOptions& options);
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// Domain id.
  int domain_id() const { return core_->options().domain_id; }
  /// Transport selection.
  Transport transport() const { return core_->options().transport; }
  /// Wakes every wait on this participant's endpoints and WaitSets (it
  /// triggers the GuardCondition they all hold); from then on their waits
  /// return at once (empty/false). Thread-safe; not signal-safe (a
  /// ShutdownSignal callback calls it from its watcher thread).
  void Interrupt() { core_->Interrupt(); }
  /// True once Interrupt() was called.
  bool interrupted() const { return core_->interrupted(); }
  /// See internal::ParticipantCore::StalledHandshakes.
  std::vector<std::string> StalledHandshakes(std::chrono::milliseconds age,
                                             const std::string& prefix) const {
    return core_->StalledHandshakes(age, prefix);
  }
  /// True when this participant runs DDS Security.
  bool secure() const { return core_->secure(); }
  /// The Fast DDS participant (for inspection; do not delete it).
  eprosima::fastdds::dds::DomainParticipant& native() const { return *core_->participant(); }
  /// Shared core, used by Writer and Reader.
  const std::shared_ptr<internal::ParticipantCore>& core() const { return core_; }

 private:
  std::shared_ptr<internal::ParticipantCore> core_;
};

/// Ends the process with exit status `code` at once, after flushing std::cout,
/// std::cerr and Fast DDS's log: static destructors do not run, among them
/// Fast DDS 2.9's DomainParticipantFactory destructor, which sleeps 100 ms.
/// For the end of main, once every Participant, Writer and Reader is gone
/// (their destructors delete the DDS entities; nothing is left to clean up).
[[noreturn]] void ExitProcess(int code);

}  // namespace dds
}  // namespace cograsp
