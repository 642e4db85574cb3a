#pragma once
// The one interface to a robot, real (Go2DdsLink) or simulated (SimLink).
//
// Threads: commands may be called from any thread. Listener callbacks run on the link's
// own thread(s) and must return quickly: hand data on (queued signal, lock-free queue).
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/types/image.hpp"
#include "core/types/point_cloud.hpp"
#include "core/types/pose.hpp"
#include "core/types/time.hpp"

namespace sitewalk::robot {

using core::Timestamp;

enum class RobotMode { Unknown, Idle, BalanceStand, Locomotion, LieDown, Damping, RecoveryStand };
enum class LinkHealth { Disconnected, Connecting, Ok, Degraded, Lost };

const char* toString(RobotMode mode);
const char* toString(LinkHealth health);

struct RobotState {
    Timestamp stamp;                     // robot clock
    core::Pose3 odom_pose = core::Pose3::Identity();  // legged odometry, odom frame
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // body frame, m/s
    double yaw_rate = 0;                 // rad/s
    double body_height = 0;              // m
    RobotMode mode = RobotMode::Unknown;
    double battery_percent = -1;         // -1 when unknown
    double battery_voltage = 0;
    std::uint32_t error_code = 0;
    LinkHealth health = LinkHealth::Disconnected;
    double latency_ms = -1;              // last request round trip, -1 when unknown
    // IMU, body frame
    Eigen::Vector3d gyro = Eigen::Vector3d::Zero();
    Eigen::Vector3d accel = Eigen::Vector3d::Zero();
    Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
};

struct VelocityCommand {
    double vx = 0, vy = 0, yaw_rate = 0;  // body frame
};

struct VelocityLimits {
    double linear = 0.15;   // m/s, per axis (the paper's navigation limits)
    double yaw_rate = 1.0;  // rad/s
};

// A camera frame as the robot sends it. (The simulator's truth about a frame travels apart,
// in robot/sim's SimCameraFrame, and only evaluation reads it.)
struct CameraFrame {
    core::EncodedImage image;
};

struct CommandResult {
    bool ok = false;
    std::string message;  // why not, in plain words
    static CommandResult success() { return {true, {}}; }
    static CommandResult failure(std::string why) { return {false, std::move(why)}; }
};

class RobotLink {
public:
    struct Listener {
        std::function<void(const RobotState&)> on_state;
        std::function<void(const core::PointCloud&)> on_sweep;   // sensor frame, per-point times
        std::function<void(const CameraFrame&)> on_camera;
        std::function<void(const std::string&)> on_alarm;         // link loss, faults
    };

    virtual ~RobotLink() = default;

    virtual std::string name() const = 0;
    virtual CommandResult connect() = 0;
    virtual void disconnect() = 0;
    virtual bool isConnected() const = 0;
    // Set before connect(); callbacks may run until disconnect() returns.
    virtual void setListener(Listener listener) = 0;
    virtual RobotState latestState() const = 0;

    // Velocity is clamped to limits() before anything is sent. The link keeps the last
    // command alive and stops the robot 0.25 s after the last call.
    virtual CommandResult move(const VelocityCommand& cmd) = 0;
    virtual CommandResult stopMove() = 0;
    virtual CommandResult standUp() = 0;
    virtual CommandResult standDown() = 0;
    virtual CommandResult balanceStand() = 0;
    virtual CommandResult recoveryStand() = 0;
    // Emergency stop: motors soft. Must work from every state.
    virtual CommandResult damp() = 0;

    virtual VelocityLimits limits() const = 0;
    virtual void setLimits(const VelocityLimits& limits) = 0;

    // Fixed transforms from the robot base to its sensors.
    virtual core::Pose3 lidarExtrinsic() const = 0;
    virtual core::Pose3 cameraExtrinsic() const = 0;
};

// Clamps each axis to the limits (shared by every link so they agree).
VelocityCommand clampToLimits(const VelocityCommand& cmd, const VelocityLimits& limits);

}  // namespace sitewalk::robot
