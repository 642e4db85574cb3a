#pragma once
// Makes the robot link for a start choice: the simulator's SimLink for a scene (the
// embedded default; with its VTK camera when an X display is there), or the real Go2 over
// CycloneDDS. Called on the robot worker's thread. Throws with a plain message on errors
// a user can meet (unknown scene, broken scene file).
#include <QStringList>
#include <memory>

#include "app/gui/start_dialog.hpp"
#include "robot/link/robot_link.hpp"

namespace sitewalk::gui {

std::unique_ptr<robot::RobotLink> makeRobotLink(const StartChoice& choice);
// The simulator's shipped scene ids ("A", "B", "C", ...).
QStringList simulatorScenes();

}  // namespace sitewalk::gui
