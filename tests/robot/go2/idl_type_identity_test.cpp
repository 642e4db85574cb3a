// Our IDL must produce exactly the robot's XTypes type identifiers, or DDS matches nothing.
// The hashes below are those in the type information Unitree's SDK (CycloneDDS 0.10.2)
// generates for the same types: one wrong field, field name or element kind (octet vs
// uint8) changes them.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "idl/go2_state.h"
#include "idl/point_cloud2.h"
#include "idl/unitree_api.h"

namespace {

std::vector<unsigned char> fromHex(const std::string& hex) {
    std::vector<unsigned char> out;
    for (std::size_t i = 0; i + 1 < hex.size(); i += 2) out.push_back(static_cast<unsigned char>(std::stoi(hex.substr(i, 2), nullptr, 16)));
    return out;
}

// An XTypes TypeIdentifier: EK_MINIMAL (0xf1) or EK_COMPLETE (0xf2) and a 14-byte hash.
bool carriesIdentifier(const dds_topic_descriptor_t& desc, unsigned char kind, const std::string& hash) {
    std::vector<unsigned char> id = fromHex(hash);
    id.insert(id.begin(), kind);
    const unsigned char* data = desc.type_information.data;
    const unsigned char* end = data + desc.type_information.sz;
    return std::search(data, end, id.begin(), id.end()) != end;
}

struct Expected {
    const char* type_name;
    const dds_topic_descriptor_t* desc;
    const char* minimal;
    const char* complete;
};

TEST(Go2Idl, topic_types_have_the_robots_type_names_and_identifiers) {
    const Expected types[] = {
        {"unitree_go::msg::dds_::SportModeState_", &unitree_go_msg_dds__SportModeState__desc,
         "9fa6ccdc5cafdeaab8a762e31044", "e59749630fff75cc170afb238783"},
        {"unitree_go::msg::dds_::LowState_", &unitree_go_msg_dds__LowState__desc,
         "853a99e23d0daa1610b65c526b40", "08f239c471d3a27e67e7c7723184"},
        {"unitree_api::msg::dds_::Request_", &unitree_api_msg_dds__Request__desc,
         "cba4dc965d393ada76b4de081925", "c47a4429fcbf539486498753c48f"},
        {"unitree_api::msg::dds_::Response_", &unitree_api_msg_dds__Response__desc,
         "48c997d379c3e18c530b5f8fe946", "d1c32cc02214901a464a6c51325d"},
        {"sensor_msgs::msg::dds_::PointCloud2_", &sensor_msgs_msg_dds__PointCloud2__desc,
         "7f62a48efc63a8a6fe5f9eda06d7", "f6f1a7b4132f17b4ae1d7377c5bc"},
    };
    for (const auto& t : types) {
        EXPECT_STREQ(t.desc->m_typename, t.type_name);
        EXPECT_TRUE(carriesIdentifier(*t.desc, 0xf1, t.minimal)) << t.type_name << " minimal type differs";
        EXPECT_TRUE(carriesIdentifier(*t.desc, 0xf2, t.complete)) << t.type_name << " complete type differs";
    }
}

}  // namespace
