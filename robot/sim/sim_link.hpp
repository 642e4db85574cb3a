#pragma once
// SimLink: the simulated Go2 behind the RobotLink interface, the app's embedded default.
// Two clocks:
//  - RealTime: connect() starts the simulator's own thread, which keeps simulated time in
//    step with the wall clock (times `speed`); listener callbacks run on that thread.
//  - Stepped: nothing runs by itself; the caller advances time with step()/runUntil() and
//    callbacks run inside those calls, on the caller's thread (tests, the CLI, benchmarks).
// Commands may be called from any thread: they are queued and reach the robot at the next
// physics step, then after the simulated command latency.
#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "robot/link/robot_link.hpp"
#include "robot/sim/sim_world.hpp"

namespace sitewalk::robot::sim {

class SimLink : public RobotLink {
public:
    enum class Clock { RealTime, Stepped };

    // Throws std::runtime_error when the camera is on and no X display can be opened.
    SimLink(std::shared_ptr<const Scene> scene, SimConfig cfg, Clock clock = Clock::RealTime,
            double speed = 1.0);
    ~SimLink() override;

    std::string name() const override;
    CommandResult connect() override;
    void disconnect() override;
    bool isConnected() const override { return connected_; }
    void setListener(Listener listener) override;
    RobotState latestState() const override;

    CommandResult move(const VelocityCommand& cmd) override;
    CommandResult stopMove() override;
    CommandResult standUp() override;
    CommandResult standDown() override;
    CommandResult balanceStand() override;
    CommandResult recoveryStand() override;
    CommandResult damp() override;

    VelocityLimits limits() const override;
    void setLimits(const VelocityLimits& limits) override;
    core::Pose3 lidarExtrinsic() const override;
    core::Pose3 cameraExtrinsic() const override;

    // Simulator extras. The rich sinks get the simulator's full outputs (ground truth poses
    // and per-hazard views); they run where the listener runs.
    void setSimSink(std::function<void(const LidarSweep&)> on_sweep,
                    std::function<void(const SimCameraFrame&)> on_camera);
    // Stepped clock only (ignored while the real-time thread runs).
    void step(double dt);
    void runUntil(core::Timestamp t);
    core::Timestamp now() const;
    core::Pose3 groundTruthPose() const;
    void setSpeed(double speed) { speed_ = speed; }
    const Scene& scene() const { return *scene_; }

private:
    CommandResult enqueue(std::function<CommandResult(SimWorld&)> op, bool needs_standing);
    void drainCommands();
    void loop();
    void installSink();

    std::shared_ptr<const Scene> scene_;
    Clock clock_;
    std::atomic<double> speed_;
    std::unique_ptr<SimWorld> world_;       // touched by the stepping thread only
    Listener listener_;
    std::function<void(const LidarSweep&)> sim_sweep_;
    std::function<void(const SimCameraFrame&)> sim_camera_;

    mutable std::mutex mutex_;              // guards the fields below
    std::vector<std::function<CommandResult(SimWorld&)>> commands_;
    RobotState latest_;
    core::Pose3 gt_pose_ = core::Pose3::Identity();
    VelocityLimits limits_;
    core::Pose3 lidar_ext_, camera_ext_;

    static constexpr double kBatteryLowPercent = 15;
    bool battery_warned_ = false;           // stepping thread only
    std::atomic<bool> connected_{false};
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

}  // namespace sitewalk::robot::sim
