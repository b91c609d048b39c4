// Transport::kUdp: UDPv4 only, no shared memory, no data-sharing, no
// intra-process shortcut; samples still flow, in one process and across
// processes. Domains 170..174.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include "cograsp/dds/participant.h"
#include "cograsp/dds/qos.h"
#include "cograsp/dds/reader.h"
#include "cograsp/dds/waitset.h"
#include "cograsp/dds/writer.h"
#include "peer_process.h"

namespace cograsp {
namespace dds {
namespace {

using namespace std::chrono_literals;
namespace fdds = eprosima::fastdds::dds;

constexpr auto kWait = 20s;  // no-hang bound

ParticipantOptions Udp(int domain_id) {
  ParticipantOptions options;
  options.domain_id = domain_id;
  options.transport = Transport::kUdp;
  options.name = "test_dds_udp";
  return options;
}

TEST(DdsUdp, ParticipantUsesOnlyUdpv4AndEndpointsHaveNoDataSharing) {
  Participant participant(Udp(170));
  const fdds::DomainParticipantQos qos = participant.native().get_qos();
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  ASSERT_EQ(qos.transport().user_transports.size(), 1u);
  EXPECT_NE(std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(
                qos.transport().user_transports[0]),
            nullptr);
  Writer<msg::Observation> writer(participant, ReliableQos());
  Reader<msg::Observation> reader(participant, ReliableQos());
  EXPECT_EQ(writer.native().get_qos().data_sharing().kind(), fdds::OFF);
  EXPECT_EQ(reader.native().get_qos().data_sharing().kind(), fdds::OFF);
  EXPECT_EQ(eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings()
                .intraprocess_delivery,
            eprosima::fastrtps::INTRAPROCESS_OFF);
}

TEST(DdsUdp, LargeHypothesisSetCrossesUdpInOneProcess) {
  Participant agent(Udp(171));
  Participant referee(Udp(171));
  Writer<msg::Hypotheses> writer(agent, ReliableQos());
  Reader<msg::Hypotheses> reader(referee, ReliableQos());
  ASSERT_TRUE(writer.WaitForReaders(1, kWait));
  msg::Hypotheses set;
  set.trial_id("big");
  set.agent_id("a1");
  // 2000 hypotheses of 16 joints: about 400 kB, far above one UDP datagram,
  // so the sample must be fragmented and reassembled.
  for (int i = 0; i < 2000; ++i) {
    msg::Hypothesis hypothesis;
    hypothesis.pose_op().position({0.001 * i, 0.0, 0.0});
    hypothesis.joints(std::vector<double>(16, 0.5 * i));
    hypothesis.quality_ts(i);
    set.hypotheses().push_back(hypothesis);
  }
  ASSERT_TRUE(writer.Write(set));
  WaitSet waits(referee, reader);
  auto received = TakeWithin(waits, reader, kWait);
  ASSERT_TRUE(received.has_value());
  EXPECT_EQ(*received, set);
}

TEST(DdsUdp, UdpChildProcessReachesUdpReader) {
  Participant referee(Udp(172));
  Reader<msg::AgentStatus> reader(referee, StatusQos(1000ms));
  testing::PeerProcess peer({"status", "172", "udp", "udp_agent", "1000"}, 30s);
  ASSERT_TRUE(peer.ready());
  WaitSet waits(referee, reader);
  auto status = TakeWithin(waits, reader, kWait);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->agent_id(), "udp_agent");
}

TEST(DdsUdp, SharedMemoryOnlyPeerCannotReachAUdpParticipant) {
  // Negative control: a peer with nothing but shared memory never discovers a
  // udp participant, so the udp participant really has no shared-memory path.
  Participant udp(Udp(173));
  Reader<msg::TrialSpec> reader(udp, TrialSpecQos());
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos shm_qos = factory->get_default_participant_qos();
  shm_qos.transport().use_builtin_transports = false;
  shm_qos.transport().user_transports.push_back(
      std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  fdds::DomainParticipant* shm = factory->create_participant(173, shm_qos);
  ASSERT_NE(shm, nullptr);
  fdds::TypeSupport type(new msg::TrialSpecPubSubType());
  ASSERT_EQ(type.register_type(shm), eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  fdds::Topic* topic = shm->create_topic(kTrialSpecTopic, type.get_type_name(),
                                         fdds::TOPIC_QOS_DEFAULT);
  fdds::Publisher* publisher = shm->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::DataWriter* writer = publisher->create_datawriter(topic, fdds::DATAWRITER_QOS_DEFAULT);
  ASSERT_NE(writer, nullptr);
  EXPECT_FALSE(reader.WaitForWriters(1, 3s));
  shm->delete_contained_entities();
  factory->delete_participant(shm);
  // Positive control on the same domain: a default (UDP + SHM) peer matches.
  ParticipantOptions both;
  both.domain_id = 173;
  Participant default_peer(both);
  Writer<msg::TrialSpec> default_writer(default_peer, TrialSpecQos());
  EXPECT_TRUE(reader.WaitForWriters(1, kWait));
}

}  // namespace
}  // namespace dds
}  // namespace cograsp
