#pragma once
// Keyboard teleoperation with a dead-man key: the robot moves only while Shift is held
// together with a motion key (W/S forward/back, A/D sideways, Q/E turn). Releasing Shift,
// or the window losing focus, stops it. Plain class, GUI thread.
#include <set>

#include "robot/link/robot_link.hpp"

namespace sitewalk::gui {

class Teleop {
public:
    // Keys are Qt::Key values; true when the key is one teleop uses.
    bool press(int key);
    bool release(int key);
    void releaseAll() { held_.clear(); }
    static bool isTeleopKey(int key);

    bool deadManHeld() const;
    // The command for the keys held now, scaled to `limits` (zero without the dead-man).
    robot::VelocityCommand command(const robot::VelocityLimits& limits) const;

private:
    std::set<int> held_;
};

}  // namespace sitewalk::gui
