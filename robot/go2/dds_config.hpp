#pragma once
// CycloneDDS configuration XML built from the link settings (network interface, multicast,
// peers). Pure function: the link hands the string to dds_create_domain().
#include <string>

#include "robot/go2/go2_settings.hpp"

namespace sitewalk::robot::go2 {

// The <CycloneDDS> document for the settings. The domain id is not in it: the caller
// passes it to dds_create_domain().
std::string makeCycloneDdsConfig(const Go2Settings& settings);

// True when the settings point at this machine only (interface "lo"), where multicast is
// unavailable and discovery must go by unicast to 127.0.0.1.
bool isLoopback(const Go2Settings& settings);

}  // namespace sitewalk::robot::go2
