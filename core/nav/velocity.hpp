#pragma once
// A body-frame velocity command, field for field the same as robot::VelocityCommand (core
// must not depend on robot/, so the autonomy worker copies it across).
namespace sitewalk::core::nav {

struct VelocityCommand {
    double vx = 0, vy = 0, yaw_rate = 0;  // m/s, m/s, rad/s in the body frame
    bool isZero() const { return vx == 0 && vy == 0 && yaw_rate == 0; }
};

}  // namespace sitewalk::core::nav
