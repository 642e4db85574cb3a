#pragma once
// Facts of Unitree's Go2 services: topic names, api ids, modes and status codes.
#include <cstdint>
#include <string>

#include "robot/link/robot_link.hpp"

namespace sitewalk::robot::go2 {

inline constexpr const char* kSportService = "sport";
inline constexpr const char* kVideoService = "videohub";

// rt/api/<service>/request and rt/api/<service>/response.
std::string requestTopic(const std::string& service);
std::string responseTopic(const std::string& service);

namespace sport_api {
inline constexpr std::int64_t kDamp = 1001;
inline constexpr std::int64_t kBalanceStand = 1002;
inline constexpr std::int64_t kStopMove = 1003;
inline constexpr std::int64_t kStandUp = 1004;
inline constexpr std::int64_t kStandDown = 1005;
inline constexpr std::int64_t kRecoveryStand = 1006;
inline constexpr std::int64_t kEuler = 1007;
inline constexpr std::int64_t kMove = 1008;
inline constexpr std::int64_t kSpeedLevel = 1015;
inline constexpr std::int64_t kHello = 1016;
}  // namespace sport_api

namespace video_api {
inline constexpr std::int64_t kGetImageSample = 1001;
}

// Name of a sport api id for logs ("Move", "Damp", ...).
const char* sportApiName(std::int64_t api_id);

// SportModeState_.mode → our mode (0 idle, 1 balance stand, 3 locomotion, 5 lie down,
// 7 damping, 8 recovery stand; anything else is Unknown).
RobotMode modeFromUnitree(std::uint8_t mode);
// The inverse, for the twin (Unknown → 0).
std::uint8_t unitreeMode(RobotMode mode);

// A plain sentence for a Response_ status code, with what to do where there is something.
std::string describeStatus(std::int32_t code);

// The Move parameter JSON {"x": vx, "y": vy, "z": vyaw}.
std::string moveParameter(const VelocityCommand& cmd);

}  // namespace sitewalk::robot::go2
