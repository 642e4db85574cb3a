#include "robot/go2/go2_api.hpp"

#include <nlohmann/json.hpp>

namespace sitewalk::robot::go2 {

std::string requestTopic(const std::string& service) { return "rt/api/" + service + "/request"; }
std::string responseTopic(const std::string& service) { return "rt/api/" + service + "/response"; }

const char* sportApiName(std::int64_t api_id) {
    switch (api_id) {
        case sport_api::kDamp: return "Damp";
        case sport_api::kBalanceStand: return "BalanceStand";
        case sport_api::kStopMove: return "StopMove";
        case sport_api::kStandUp: return "StandUp";
        case sport_api::kStandDown: return "StandDown";
        case sport_api::kRecoveryStand: return "RecoveryStand";
        case sport_api::kEuler: return "Euler";
        case sport_api::kMove: return "Move";
        case sport_api::kSpeedLevel: return "SpeedLevel";
        case sport_api::kHello: return "Hello";
        default: return "unknown api";
    }
}

RobotMode modeFromUnitree(std::uint8_t mode) {
    switch (mode) {
        case 0: return RobotMode::Idle;
        case 1: return RobotMode::BalanceStand;
        case 3: return RobotMode::Locomotion;
        case 5: return RobotMode::LieDown;
        case 7: return RobotMode::Damping;
        case 8: return RobotMode::RecoveryStand;
        default: return RobotMode::Unknown;
    }
}

std::uint8_t unitreeMode(RobotMode mode) {
    switch (mode) {
        case RobotMode::BalanceStand: return 1;
        case RobotMode::Locomotion: return 3;
        case RobotMode::LieDown: return 5;
        case RobotMode::Damping: return 7;
        case RobotMode::RecoveryStand: return 8;
        case RobotMode::Idle: case RobotMode::Unknown: break;
    }
    return 0;
}

std::string describeStatus(std::int32_t code) {
    // Codes from Unitree's SDK (common, internal RPC and sport errors).
    switch (code) {
        case 0: return "done";
        case 3001: return "the robot reported an unknown error";
        case 3102: return "the request could not be sent";
        case 3103: return "the robot does not offer this command";
        case 3104: return "the robot did not answer in time";
        case 3105: return "the robot's answer was for another command";
        case 3106: return "the robot's answer could not be read";
        case 3107: return "the control lease is not valid: another controller may hold the robot";
        case 3201: return "the robot could not send its answer";
        case 3202: return "the robot had an internal error: try again, then restart the robot";
        case 3203: return "this firmware does not implement the command";
        case 3204: return "the robot refused the command's parameters";
        case 3205: return "the robot is controlled by another client (lease denied): release it there first";
        case 3206: case 3207: return "the robot's control lease is in a bad state: reconnect";
        case 4101: return "the robot rejected the path";
        case 4201: return "the robot's sport service timed out";
        case 4205: return "the sport service is not running: switch the robot to sport mode (app or remote)";
        default: break;
    }
    return "the robot answered with error code " + std::to_string(code);
}

std::string moveParameter(const VelocityCommand& cmd) {
    return nlohmann::json{{"x", cmd.vx}, {"y", cmd.vy}, {"z", cmd.yaw_rate}}.dump();
}

}  // namespace sitewalk::robot::go2
