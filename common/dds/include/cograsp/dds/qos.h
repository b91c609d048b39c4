#pragma once
/// @file
/// The QoS of every cograsp topic, named in this one place (DESIGN section 8).

#include <chrono>
#include <cstdint>
#include <optional>

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "cograsp/dds/participant.h"

namespace cograsp {
namespace dds {

/// Whether late-joining readers receive samples written before they matched.
enum class Durability {
  /// Only samples written after matching.
  kVolatile,
  /// The writer keeps its history for late joiners.
  kTransientLocal,
};

/// The QoS of one topic, the same for its writers and readers. Every cograsp
/// topic is reliable.
struct TopicQos {
  /// Durability of writers and readers.
  Durability durability = Durability::kVolatile;
  /// Keep-last depth per instance; 0 means keep-all (nothing is dropped).
  std::int32_t history_depth = 0;
  /// Readers' keep-last depth when it differs from history_depth (0: keep-all;
  /// -1: history_depth). Durability replays the writer's history only, so a
  /// deeper reader changes what a late joiner receives in nothing.
  std::int32_t reader_history_depth = -1;
  /// Liveliness lease (writers offer it, readers request it); empty = none.
  /// Kind MANUAL_BY_TOPIC: each Writer asserts its own liveliness from a
  /// thread every lease/20 (see qos.cc for why not AUTOMATIC), so a writer is
  /// alive exactly while its process runs, even over a lossy link.
  std::optional<std::chrono::milliseconds> liveliness_lease;
};

/// Default liveliness lease of the agent status topic.
inline constexpr std::chrono::milliseconds kDefaultStatusLease{2000};

/// Heartbeat period of every writer instead of Fast DDS 2.9's default of 3 s
/// (a period an XML profile sets is kept). A reader acknowledges samples only
/// in answer to a heartbeat, and a reliable writer sends periodic heartbeats
/// only while a matched reader has not acknowledged everything (an idle writer
/// sends none): so this is about how long WaitForAcknowledgments waits after
/// the last write (the referee's last result, an agent's shutdown), and how
/// soon a lost datagram is repaired.
inline constexpr std::chrono::milliseconds kHeartbeatPeriod{10};

/// Keep-last depth per agent of the agent status topic: a live reader sees
/// every transition unless an agent publishes more than this many unread.
inline constexpr std::int32_t kStatusHistoryDepth = 16;

/// Trial spec: reliable, transient-local, keep-last 1 for writers (the topic is
/// unkeyed, so a late joiner receives the trial currently announced) and
/// kStatusHistoryDepth for readers (a burst of specs cannot displace one
/// before it is taken).
TopicQos TrialSpecQos();

/// Agent status: reliable, transient-local, keep-last kStatusHistoryDepth per
/// agent, liveliness lease `lease` (asserted every lease/20 by the writer).
TopicQos StatusQos(std::chrono::milliseconds lease = kDefaultStatusLease);

/// Hypotheses, executed grasp and observation: reliable, keep-all. Also
/// transient-local, so a sample written just before its reader was discovered
/// is still delivered (no discovery race between agents).
TopicQos ReliableQos();

/// Trial result: reliable, transient-local, keep-all.
TopicQos ResultQos();

/// Writer QoS for `qos`, starting from the publisher's default QoS (so XML
/// profiles apply), with unlimited resource limits, dynamic payload memory,
/// kHeartbeatPeriod unless a profile sets the period and, for
/// Transport::kUdp, data-sharing off.
eprosima::fastdds::dds::DataWriterQos MakeWriterQos(const internal::ParticipantCore& core,
                                                    const TopicQos& qos);

/// Reader QoS for `qos`, starting from the subscriber's default QoS, with the
/// same adjustments as MakeWriterQos except the heartbeat period (a writer's).
eprosima::fastdds::dds::DataReaderQos MakeReaderQos(const internal::ParticipantCore& core,
                                                    const TopicQos& qos);

}  // namespace dds
}  // namespace cograsp
