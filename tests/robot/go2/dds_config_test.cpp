#include "robot/go2/dds_config.hpp"

#include <gtest/gtest.h>

#include "robot/go2/dds_participant.hpp"

namespace sitewalk::robot::go2 {
namespace {

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(DdsConfig, robot_interface_is_pinned_and_multicast_left_on) {
    Go2Settings s;
    s.network_interface = "enp3s0";
    const std::string xml = makeCycloneDdsConfig(s);
    EXPECT_TRUE(contains(xml, "<NetworkInterface name=\"enp3s0\"/>")) << xml;
    EXPECT_TRUE(contains(xml, "<AllowMulticast>default</AllowMulticast>")) << xml;
    EXPECT_FALSE(contains(xml, "<Peers>")) << xml;
}

TEST(DdsConfig, loopback_discovers_by_unicast_to_localhost) {
    Go2Settings s;
    s.network_interface = "lo";
    const std::string xml = makeCycloneDdsConfig(s);
    EXPECT_TRUE(contains(xml, "<AllowMulticast>false</AllowMulticast>")) << xml;
    EXPECT_TRUE(contains(xml, "<Peer address=\"127.0.0.1\"/>")) << xml;
    EXPECT_TRUE(contains(xml, "<ParticipantIndex>auto</ParticipantIndex>")) << xml;
}

TEST(DdsConfig, no_interface_lets_cyclonedds_choose) {
    const std::string xml = makeCycloneDdsConfig(Go2Settings{});
    EXPECT_FALSE(contains(xml, "NetworkInterface")) << xml;
}

TEST(DdsConfig, names_are_escaped) {
    Go2Settings s;
    s.network_interface = "a\"<b>";
    const std::string xml = makeCycloneDdsConfig(s);
    EXPECT_TRUE(contains(xml, "a&quot;&lt;b&gt;")) << xml;
}

TEST(DdsConfig, cyclonedds_accepts_the_loopback_configuration) {
    Go2Settings s;
    s.network_interface = "lo";
    s.domain_id = 58;
    std::string error;
    auto p = DdsParticipant::open(s, &error);
    ASSERT_TRUE(p) << error;
    EXPECT_GT(p->handle(), 0);
}

TEST(DdsConfig, unknown_interface_gives_a_message_naming_the_setting) {
    Go2Settings s;
    s.network_interface = "nosuchif0";
    s.domain_id = 59;
    std::string error;
    auto p = DdsParticipant::open(s, &error);
    EXPECT_FALSE(p);
    EXPECT_TRUE(contains(error, "nosuchif0")) << error;
    EXPECT_TRUE(contains(error, "network interface setting")) << error;
}

TEST(DdsConfig, domain_id_out_of_range_is_refused) {
    Go2Settings s;
    s.domain_id = 400;
    std::string error;
    EXPECT_FALSE(DdsParticipant::open(s, &error));
    EXPECT_FALSE(error.empty());
}

}  // namespace
}  // namespace sitewalk::robot::go2
