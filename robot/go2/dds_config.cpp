#include "robot/go2/dds_config.hpp"

#include <sstream>

namespace sitewalk::robot::go2 {
namespace {

std::string xmlEscape(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default: out += c;
        }
    }
    return out;
}

}  // namespace

bool isLoopback(const Go2Settings& settings) {
    return settings.network_interface == "lo";
}

std::string makeCycloneDdsConfig(const Go2Settings& settings) {
    const bool loopback = isLoopback(settings);
    const bool multicast = settings.allow_multicast && !loopback;
    std::vector<std::string> peers = settings.peers;
    if (loopback && peers.empty()) peers.push_back("127.0.0.1");

    std::ostringstream xml;
    xml << "<CycloneDDS><Domain id=\"any\"><General>";
    if (!settings.network_interface.empty()) {
        xml << "<Interfaces><NetworkInterface name=\"" << xmlEscape(settings.network_interface)
            << "\"" << (multicast ? "" : " multicast=\"false\"") << "/></Interfaces>";
    }
    xml << "<AllowMulticast>" << (multicast ? "default" : "false") << "</AllowMulticast>";
    xml << "</General><Discovery>";
    if (!peers.empty()) {
        // Unicast discovery only reaches participants on well-known ports.
        xml << "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>";
        xml << "<Peers>";
        for (const auto& peer : peers) xml << "<Peer address=\"" << xmlEscape(peer) << "\"/>";
        xml << "</Peers>";
    }
    xml << "</Discovery></Domain></CycloneDDS>";
    return xml.str();
}

}  // namespace sitewalk::robot::go2
