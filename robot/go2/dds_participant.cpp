#include "robot/go2/dds_participant.hpp"

#include "robot/go2/dds_config.hpp"

namespace sitewalk::robot::go2 {

std::string ddsError(dds_return_t rc) {
    const char* text = dds_strretcode(rc);
    return text ? std::string(text) : "DDS error " + std::to_string(rc);
}

std::unique_ptr<DdsParticipant> DdsParticipant::open(const Go2Settings& settings, std::string* error) {
    if (settings.domain_id < 0 || settings.domain_id > 232) {
        *error = "The DDS domain id must be between 0 and 232 (the Go2 uses 0).";
        return nullptr;
    }
    std::unique_ptr<DdsParticipant> p(new DdsParticipant);
    const auto domain_id = static_cast<dds_domainid_t>(settings.domain_id);
    const std::string config = makeCycloneDdsConfig(settings);
    const dds_entity_t domain = dds_create_domain(domain_id, config.c_str());
    // A domain another object of this process already created is shared as it is.
    if (domain > 0) {
        p->domain_ = domain;
    } else if (domain != DDS_RETCODE_PRECONDITION_NOT_MET) {
        *error = "Could not start DDS on network interface '" + settings.network_interface + "' (" +
                 ddsError(domain) + "). Check the network interface setting: it must name an "
                 "interface of this computer that is up, e.g. the Ethernet port wired to the robot.";
        return nullptr;
    }
    p->participant_ = dds_create_participant(domain_id, nullptr, nullptr);
    if (p->participant_ < 0) {
        *error = "Could not join DDS domain " + std::to_string(settings.domain_id) + ": " +
                 ddsError(p->participant_);
        p->participant_ = 0;
        return nullptr;
    }
    return p;
}

DdsParticipant::~DdsParticipant() {
    if (participant_ > 0) dds_delete(participant_);
    if (domain_ > 0) dds_delete(domain_);
}

dds_entity_t DdsParticipant::topic(const dds_topic_descriptor_t* type, const std::string& name,
                                   std::string* error) {
    const dds_entity_t t = dds_create_topic(participant_, type, name.c_str(), nullptr, nullptr);
    if (t < 0) *error = "Could not create DDS topic " + name + ": " + ddsError(t);
    return t;
}

dds_entity_t DdsParticipant::reader(dds_entity_t topic, int depth, std::string* error) {
    dds_qos_t* qos = dds_create_qos();
    dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, depth);
    const dds_entity_t r = dds_create_reader(participant_, topic, qos, nullptr);
    dds_delete_qos(qos);
    if (r < 0) *error = "Could not create a DDS reader: " + ddsError(r);
    return r;
}

dds_entity_t DdsParticipant::writer(dds_entity_t topic, bool reliable, std::string* error) {
    dds_qos_t* qos = dds_create_qos();
    dds_qset_reliability(qos, reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                         DDS_MSECS(100));
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 8);
    const dds_entity_t w = dds_create_writer(participant_, topic, qos, nullptr);
    dds_delete_qos(qos);
    if (w < 0) *error = "Could not create a DDS writer: " + ddsError(w);
    return w;
}

}  // namespace sitewalk::robot::go2
