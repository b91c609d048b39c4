// config/dds/udp_only.xml, loaded through FASTRTPS_DEFAULT_PROFILES_FILE (the
// test sets the variable before Fast DDS first runs), turns a
// Transport::kDefault participant into a UDPv4-only one: our QoS start from
// the XML defaults. Domains 180..184.
#include <gtest/gtest.h>

#include <stdlib.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <string>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include "cograsp/dds/participant.h"
#include "cograsp/dds/qos.h"
#include "cograsp/dds/reader.h"
#include "cograsp/dds/waitset.h"
#include "cograsp/dds/writer.h"

namespace cograsp {
namespace dds {
namespace {

using namespace std::chrono_literals;
namespace fdds = eprosima::fastdds::dds;

class DdsProfiles : public ::testing::Test {
 protected:
  void SetUp() override {
    // Exactly what a user does: the variable is read when the factory first
    // loads its profiles, which no code of this test process did yet.
    const std::string path = std::string(COGRASP_SOURCE_DIR) + "/config/dds/udp_only.xml";
    ASSERT_TRUE(std::ifstream(path).good()) << path;
    ASSERT_EQ(::setenv("FASTRTPS_DEFAULT_PROFILES_FILE", path.c_str(), 1), 0);
  }
};

TEST_F(DdsProfiles, UdpOnlyProfileAppliesToDefaultTransport) {
  ParticipantOptions options;
  options.domain_id = 180;
  Participant participant(options);
  const fdds::DomainParticipantQos qos = participant.native().get_qos();
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  ASSERT_EQ(qos.transport().user_transports.size(), 1u);
  EXPECT_NE(std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(
                qos.transport().user_transports[0]),
            nullptr);
  EXPECT_EQ(eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings()
                .intraprocess_delivery,
            eprosima::fastrtps::INTRAPROCESS_OFF);

  Writer<msg::TrialResult> writer(participant, ResultQos());
  Reader<msg::TrialResult> reader(participant, ResultQos());
  EXPECT_EQ(writer.native().get_qos().data_sharing().kind(), fdds::OFF);
  EXPECT_EQ(reader.native().get_qos().data_sharing().kind(), fdds::OFF);
  // Our named QoS still apply on top of the profile.
  EXPECT_EQ(writer.native().get_qos().durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);

  msg::TrialResult result;
  result.trial_id("profile");
  result.status("ok");
  result.choices({1, 2});
  ASSERT_TRUE(writer.Write(result));
  WaitSet waits(participant, reader);
  auto received = TakeWithin(waits, reader, 20s);
  ASSERT_TRUE(received.has_value());
  EXPECT_EQ(*received, result);
}

}  // namespace
}  // namespace dds
}  // namespace cograsp
