#include "robot/link/robot_link.hpp"

#include <algorithm>

namespace sitewalk::robot {

const char* toString(RobotMode mode) {
    switch (mode) {
        case RobotMode::Idle: return "idle";
        case RobotMode::BalanceStand: return "balance stand";
        case RobotMode::Locomotion: return "walking";
        case RobotMode::LieDown: return "lying down";
        case RobotMode::Damping: return "damped (emergency stop)";
        case RobotMode::RecoveryStand: return "recovery stand";
        case RobotMode::Unknown: break;
    }
    return "unknown";
}

const char* toString(LinkHealth health) {
    switch (health) {
        case LinkHealth::Disconnected: return "disconnected";
        case LinkHealth::Connecting: return "connecting";
        case LinkHealth::Ok: return "ok";
        case LinkHealth::Degraded: return "degraded";
        case LinkHealth::Lost: return "lost";
    }
    return "unknown";
}

VelocityCommand clampToLimits(const VelocityCommand& cmd, const VelocityLimits& limits) {
    auto clamp = [](double v, double lim) {
        if (!(v == v)) return 0.0;  // NaN never reaches the motors
        return std::clamp(v, -lim, lim);
    };
    return {clamp(cmd.vx, limits.linear), clamp(cmd.vy, limits.linear),
            clamp(cmd.yaw_rate, limits.yaw_rate)};
}

}  // namespace sitewalk::robot
