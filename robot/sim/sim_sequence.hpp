#pragma once
// SimSequence: a ready-made LiDAR + odometry sequence with ground truth, for the SLAM bench
// and navigation tests. It walks the simulated Go2 along the scene's route with a waypoint
// follower (or a MotionDriver you give it) and hands out one sample per LiDAR sweep. No
// camera, so no display is needed.
//
//   SimSequence seq(loadSceneShared("corridor"), {.sim = {.seed = 3}});
//   while (auto s = seq.next()) {
//       slam.add(s->sweep.cloud, s->sweep.odom_start, s->sweep.odom_end);   // sensor frame
//       truth.push_back(s->sweep.gt_base_start * seq.lidarExtrinsic());     // world <- lidar
//   }
//
// Deterministic given the scene and seed. Not thread-safe; runs as fast as the CPU allows.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "robot/sim/motion_driver.hpp"
#include "robot/sim/route_follower.hpp"
#include "robot/sim/sim_world.hpp"

namespace sitewalk::robot::sim {

struct SimSequenceConfig {
    SimConfig sim;                  // camera is forced off
    FollowerConfig follower;
    double control_hz = 20;
    double max_duration_s = 3600;   // simulated seconds; the sequence ends after this
    double settle_s = 1.0;          // stand still this long before walking
    double tail_s = 1.0;            // and after the route ends
};

struct SequenceSample {
    LidarSweep sweep;
    std::vector<RobotState> states;  // odometry + IMU at the state rate since the last sample
    double progress = 0;             // 0..1 along the route
};

// Loads a shipped scene (or a path) into the shared pointer SimWorld wants.
std::shared_ptr<const Scene> loadSceneShared(const std::string& name_or_path);

class SimSequence {
public:
    SimSequence(std::shared_ptr<const Scene> scene, SimSequenceConfig cfg = {});
    // Replaces the route follower (call before the first next()).
    void setDriver(std::unique_ptr<MotionDriver> driver) { driver_ = std::move(driver); }

    // The next sweep, or nullopt when the route is done (or max_duration_s has passed).
    std::optional<SequenceSample> next();
    bool finished() const { return done_; }

    // Ground truth over the whole run so far (world <- base), interpolated.
    core::Pose3 gtBasePoseAt(core::Timestamp t) const;
    struct TruthSample {
        core::Timestamp t;
        core::Pose3 base;
    };
    const std::vector<TruthSample>& groundTruth() const { return truth_; }

    core::Pose3 lidarExtrinsic() const { return world_->lidarExtrinsic(); }
    SimWorld& world() { return *world_; }
    const Scene& scene() const { return world_->scene(); }

private:
    SimSequenceConfig cfg_;
    std::unique_ptr<SimWorld> world_;
    std::unique_ptr<MotionDriver> driver_;
    std::vector<TruthSample> truth_;
    std::vector<RobotState> states_;
    std::optional<LidarSweep> pending_;
    RobotState last_state_;
    core::Timestamp walk_from_, end_at_;
    bool route_done_ = false, done_ = false;
};

}  // namespace sitewalk::robot::sim
