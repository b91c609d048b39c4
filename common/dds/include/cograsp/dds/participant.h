#pragma once
/// @file
/// A DDS domain participant that owns every entity it creates.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <array>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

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

/// Mutex and condition variable of one waitable endpoint; Participant::Interrupt
/// wakes every one of them.
struct WaitState {
  /// Guards the endpoint's state.
  std::mutex mutex;
  /// Notified whenever the endpoint's state changes.
  std::condition_variable changed;
};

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
  eprosima::fastdds::dds::Topic* AcquireTopic(
      const std::string& name, const eprosima::fastdds::dds::TypeSupport& type);
  /// Drops one use of topic `name`; deletes it when unused.
  void ReleaseTopic(const std::string& name);

  /// Adds an endpoint's wait state to those Interrupt() wakes.
  void AddWaitState(const std::shared_ptr<WaitState>& state);
  /// Sets the interrupted flag and wakes every waiting endpoint and every
  /// WaitForActivity.
  void Interrupt();
  /// True once Interrupt() was called.
  bool interrupted() const { return interrupted_.load(); }

  /// Counts one event on an endpoint (a sample, a writer lost, a match
  /// change) and wakes every WaitForActivity. Endpoints call it from Fast DDS
  /// threads after their own state is updated.
  void NotifyActivity();
  /// Number of endpoint events so far.
  std::uint64_t activity() const;
  /// Waits until activity() differs from `seen`, Interrupt(), or `timeout`
  /// passes; true unless it timed out.
  bool WaitForActivity(std::uint64_t seen, std::chrono::milliseconds timeout) const;

  /// True when this participant runs DDS Security.
  bool secure() const { return options_.security.enabled(); }
  /// With security on: whether the remote writer `writer` (GUID bytes, as in
  /// SampleInfo::publication_handle) publishes in partition `id`, i.e. whether
  /// its participant's permissions let it speak as `id`. Waits up to `timeout`
  /// for the writer's discovery data when a sample overtook it. True when
  /// security is off.
  bool WriterPublishesAs(const std::array<std::uint8_t, 16>& writer, const std::string& id,
                         std::chrono::milliseconds timeout) const;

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

  ParticipantOptions options_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex topics_mutex_;
  std::map<std::string, TopicUse> topics_;
  std::mutex wait_states_mutex_;
  std::vector<std::weak_ptr<WaitState>> wait_states_;
  std::atomic<bool> interrupted_{false};
  mutable std::mutex activity_mutex_;
  mutable std::condition_variable activity_changed_;
  std::uint64_t activity_ = 0;  // guarded by activity_mutex_
  mutable std::mutex writers_mutex_;
  mutable std::condition_variable writers_changed_;
  // Partitions of every remote writer discovered (guarded by writers_mutex_).
  std::map<std::array<std::uint8_t, 16>, std::vector<std::string>> writer_partitions_;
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
  /// Wakes every wait on this participant's endpoints; from then on their
  /// waits return at once (empty/false). Thread-safe; not signal-safe.
  void Interrupt() { core_->Interrupt(); }
  /// True once Interrupt() was called.
  bool interrupted() const { return core_->interrupted(); }
  /// Number of events so far on all of this participant's readers and writers
  /// (samples received, writers lost, matches changed): one counter for the
  /// whole node, so that a node can wait for "anything new" on several readers.
  /// Read it before draining the readers, then WaitForActivity(seen, …): an
  /// event between the two is never missed.
  std::uint64_t activity() const { return core_->activity(); }
  /// Waits until activity() differs from `seen`, Interrupt() was called, or
  /// `timeout` passes; true unless it timed out.
  bool WaitForActivity(std::uint64_t seen, std::chrono::milliseconds timeout) const {
    return core_->WaitForActivity(seen, timeout);
  }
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
