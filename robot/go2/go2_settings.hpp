#pragma once
// Settings of the real Go2 link: where the robot is on the network and which topics and
// rates to use. Plain data, set before Go2DdsLink::connect().
#include <array>
#include <string>
#include <vector>

namespace sitewalk::robot::go2 {

struct Go2Settings {
    // Network: the laptop's interface on the robot's 192.168.123.0/24 network (e.g.
    // "enp3s0"); empty lets CycloneDDS choose. "lo" runs against a twin on this machine.
    std::string network_interface;
    int domain_id = 0;                        // the robot uses 0
    std::vector<std::string> peers;           // unicast discovery peers (needed where multicast is off)
    bool allow_multicast = true;              // forced off on "lo" (no multicast there)

    // Topics.
    std::string lidar_topic = "rt/utlidar/cloud";  // or an external driver's, e.g. rt/rslidar_points
    std::string state_topic = "rt/sportmodestate";
    std::string low_state_topic = "rt/lowstate";

    // Camera frames from the videohub service; 0 turns the camera off.
    double camera_rate_hz = 2.0;

    // Sensor mounts on the base, x y z (m) roll pitch yaw (rad). Defaults: the built-in L1
    // LiDAR ("radar" joint) and the front camera of Unitree's Go2 URDF. Set the LiDAR's for
    // an external one.
    std::array<double, 6> lidar_mount = {0.28945, 0.0, -0.046825, 0.0, 2.8782, 0.0};
    std::array<double, 6> camera_mount = {0.32715, -0.00003, 0.04297, 0.0, 0.0, 0.0};

    // Timing (seconds).
    double connect_timeout_s = 3.0;  // first state must arrive within this
    double request_timeout_s = 1.0;  // reply to a sport command
    double camera_timeout_s = 1.0;   // reply to an image request
    double move_resend_hz = 20.0;    // Move re-sent while a velocity is held
    double move_hold_s = 0.25;       // StopMove this long after the last move()
    double link_loss_s = 0.5;        // no state for this long = link lost
    double degraded_s = 0.2;         // no state for this long = degraded
};

}  // namespace sitewalk::robot::go2
