#pragma once
// The real Unitree Go2 (EDU) over its Ethernet port: CycloneDDS 0.10.2, the robot's own
// message types (robot/go2/idl/), no ROS 2.
//
// State comes from rt/sportmodestate (+ battery from rt/lowstate), commands go to the
// sport service (rt/api/sport/request, replies on /response matched by identity.id), the
// LiDAR from a PointCloud2 topic, camera frames from the videohub service.
//
// Motion safety: Move re-sent at 20 Hz while move() keeps being called; StopMove 0.25 s
// after the last move(); no state for 0.5 s = link lost: alarm, health Lost, no motion
// sent until state returns. damp() is sent whatever the state.
//
// Threads: commands from any thread (they block up to request_timeout_s for the reply,
// move() never blocks). Listener callbacks run on the link's reader thread (state, LiDAR,
// camera) or control thread (alarms, health changes).
#include <memory>
#include <string>

#include "robot/go2/go2_settings.hpp"
#include "robot/link/robot_link.hpp"

namespace sitewalk::robot::go2 {

class Go2DdsLink : public RobotLink {
public:
    struct Stats {
        std::uint64_t states = 0, low_states = 0;
        std::uint64_t clouds = 0, clouds_rejected = 0;
        std::uint64_t camera_frames = 0, camera_timeouts = 0;
        std::uint64_t moves_sent = 0, stops_sent = 0;
        std::uint64_t replies_unmatched = 0;  // replies for nobody here (other clients, late)
        std::string last_cloud_error;
    };

    explicit Go2DdsLink(Go2Settings settings = {});
    ~Go2DdsLink() override;

    std::string name() const override;
    CommandResult connect() override;
    void disconnect() override;
    bool isConnected() const override;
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

    const Go2Settings& settings() const { return settings_; }
    Stats stats() const;

private:
    struct Impl;
    Go2Settings settings_;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sitewalk::robot::go2
