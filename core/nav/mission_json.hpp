#pragma once
// Missions as JSON files (format "sitewalk.mission", version 1):
// {"format": "sitewalk.mission", "version": 1, "name": "...", "loops": 1, "frame": "map",
//  "waypoints": [{"x": 1.0, "y": 2.0, "yaw": 0.0, "use_yaw": false, "name": "",
//                 "actions": [{"type": "capture_burst", "count": 5, "interval": 0.5},
//                             {"type": "turn_360"}, {"type": "pause", "duration": 3}]}]}
#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/nav/mission.hpp"

namespace sitewalk::core::nav {

// Thrown with a message a user can act on (which file, what is wrong in it).
class MissionFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

std::string missionToJson(const Mission& mission);
Mission missionFromJson(const std::string& text);  // throws MissionFileError
void saveMission(const Mission& mission, const std::filesystem::path& file);  // throws MissionFileError
Mission loadMission(const std::filesystem::path& file);                       // throws MissionFileError

}  // namespace sitewalk::core::nav
