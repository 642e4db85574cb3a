#pragma once
// A CycloneDDS participant on a domain configured from Go2Settings (interface, multicast,
// peers), owning the domain when it created it. Shared by the link and the test twin.
// Owns its DDS entities; deleting it deletes everything created under it.
#include <dds/dds.h>

#include <memory>
#include <string>

#include "robot/go2/go2_settings.hpp"

namespace sitewalk::robot::go2 {

class DdsParticipant {
public:
    // Empty with `error` set when DDS cannot start (bad interface name, no such domain).
    static std::unique_ptr<DdsParticipant> open(const Go2Settings& settings, std::string* error);
    ~DdsParticipant();
    DdsParticipant(const DdsParticipant&) = delete;
    DdsParticipant& operator=(const DdsParticipant&) = delete;

    dds_entity_t handle() const { return participant_; }

    // Topic, reader and writer helpers; negative handles on failure (message in `error`).
    dds_entity_t topic(const dds_topic_descriptor_t* type, const std::string& name, std::string* error);
    // Readers take whatever the robot publishes (best effort matches any writer); `depth`
    // samples are kept until taken.
    dds_entity_t reader(dds_entity_t topic, int depth, std::string* error);
    // Requests go reliable, as the robot's service readers expect; streams may go best effort.
    dds_entity_t writer(dds_entity_t topic, bool reliable, std::string* error);

private:
    DdsParticipant() = default;
    dds_entity_t domain_ = 0;  // 0 when the domain already existed in this process
    dds_entity_t participant_ = 0;
};

// A readable sentence for a DDS return code.
std::string ddsError(dds_return_t rc);

}  // namespace sitewalk::robot::go2
