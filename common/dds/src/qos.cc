#include "cograsp/dds/qos.h"

#include "cograsp/dds/endpoint.h"

namespace cograsp {
namespace dds {

namespace fdds = eprosima::fastdds::dds;

TopicQos TrialSpecQos() {
  TopicQos qos;
  qos.durability = Durability::kTransientLocal;
  qos.history_depth = 1;  // the writer keeps the current trial (late joiners get it)
  // A reader keeps more: specs arriving in one datagram (or from a second,
  // hostile writer) would otherwise replace each other in its history before
  // the listener takes them, and a burst could displace the real spec.
  qos.reader_history_depth = kStatusHistoryDepth;
  return qos;
}

TopicQos StatusQos(std::chrono::milliseconds lease) {
  TopicQos qos;
  qos.durability = Durability::kTransientLocal;
  qos.history_depth = kStatusHistoryDepth;
  qos.liveliness_lease = lease;
  return qos;
}

TopicQos ReliableQos() {
  TopicQos qos;
  qos.durability = Durability::kTransientLocal;
  qos.history_depth = 0;
  return qos;
}

TopicQos ResultQos() {
  TopicQos qos;
  qos.durability = Durability::kTransientLocal;
  qos.history_depth = 0;
  return qos;
}

namespace {

// The policies writers and readers share; `EndpointQos` is DataWriterQos or DataReaderQos.
template <class EndpointQos>
void ApplyCommon(const internal::ParticipantCore& core, const TopicQos& topic, EndpointQos& qos) {
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = topic.durability == Durability::kTransientLocal
                              ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS
                              : fdds::VOLATILE_DURABILITY_QOS;
  if (topic.history_depth > 0) {
    qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = topic.history_depth;
  } else {
    qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
  }
  // Unlimited instances and samples (<= 0 means infinite); the defaults (10
  // instances) would refuse the 11th observation instance.
  qos.resource_limits().max_samples = 0;
  qos.resource_limits().max_instances = 0;
  qos.resource_limits().max_samples_per_instance = 0;
  qos.resource_limits().allocated_samples = 1;
  // Messages have unbounded sequences: allocate payloads as they come instead
  // of preallocating the generated worst-case size per sample.
  qos.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
  if (topic.liveliness_lease) {
    // MANUAL_BY_TOPIC, asserted per writer by the Writer's own thread: Fast DDS
    // 2.9 asserts every AUTOMATIC (and MANUAL_BY_PARTICIPANT) writer of the same
    // kind as soon as any remote participant is alive (eProsima/Fast-DDS#4373,
    // fixed in 2.10+), so a killed agent would only be noticed when its
    // participant lease (20 s) expires.
    qos.liveliness().kind = fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS;
    qos.liveliness().lease_duration = internal::ToDuration(*topic.liveliness_lease);
  }
  if (core.options().transport == Transport::kUdp) qos.data_sharing().off();
}

// Sets *value to `ours` if it still has Fast DDS's default: a value an XML
// profile sets stays (config/dds/udp_faults.xml tunes it for lossy links).
void ReplaceDefault(eprosima::fastrtps::Duration_t* value,
                    const eprosima::fastrtps::Duration_t& fastdds_default,
                    std::chrono::milliseconds ours) {
  if (*value == fastdds_default) *value = internal::ToDuration(ours);
}

}  // namespace

fdds::DataWriterQos MakeWriterQos(const internal::ParticipantCore& core, const TopicQos& topic) {
  fdds::DataWriterQos qos = core.publisher()->get_default_datawriter_qos();
  ApplyCommon(core, topic, qos);
  auto& times = qos.reliable_writer_qos().times;
  const fdds::DataWriterQos fastdds_default;
  const auto& fastdds = fastdds_default.reliable_writer_qos().times;
  ReplaceDefault(&times.heartbeatPeriod, fastdds.heartbeatPeriod, kHeartbeatPeriod);
  return qos;
}

fdds::DataReaderQos MakeReaderQos(const internal::ParticipantCore& core, const TopicQos& topic) {
  fdds::DataReaderQos qos = core.subscriber()->get_default_datareader_qos();
  ApplyCommon(core, topic, qos);
  if (topic.reader_history_depth > 0) {
    qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = topic.reader_history_depth;
  } else if (topic.reader_history_depth == 0) {
    qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
  }
  return qos;
}

}  // namespace dds
}  // namespace cograsp
