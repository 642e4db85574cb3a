#include "app/gui/teleop.hpp"

#include <Qt>

namespace sitewalk::gui {

bool Teleop::isTeleopKey(int key) {
    switch (key) {
        case Qt::Key_Shift:
        case Qt::Key_W:
        case Qt::Key_S:
        case Qt::Key_A:
        case Qt::Key_D:
        case Qt::Key_Q:
        case Qt::Key_E: return true;
        default: return false;
    }
}

bool Teleop::press(int key) {
    if (!isTeleopKey(key)) return false;
    held_.insert(key);
    return true;
}

bool Teleop::release(int key) {
    if (!isTeleopKey(key)) return false;
    held_.erase(key);
    return true;
}

bool Teleop::deadManHeld() const { return held_.count(Qt::Key_Shift) > 0; }

robot::VelocityCommand Teleop::command(const robot::VelocityLimits& limits) const {
    robot::VelocityCommand c;
    if (!deadManHeld()) return c;
    auto axis = [this](int plus, int minus) {
        return (held_.count(plus) ? 1.0 : 0.0) - (held_.count(minus) ? 1.0 : 0.0);
    };
    c.vx = axis(Qt::Key_W, Qt::Key_S) * limits.linear;
    c.vy = axis(Qt::Key_A, Qt::Key_D) * limits.linear;
    c.yaw_rate = axis(Qt::Key_Q, Qt::Key_E) * limits.yaw_rate;
    return c;
}

}  // namespace sitewalk::gui
