#pragma once
// Drives the navigation stack in the simulator, stepped (faster than real time): each 50 ms
// the SimWorld advances, the newest LiDAR sweep rebuilds the local costmap, the mission
// executor ticks with the ground-truth pose (SLAM stands aside) and its command goes to the
// robot. Tracks collisions of the true footprint with the scene and with a scripted worker
// who walks through the site (the simulator's scenes are static, so the worker is added to
// the sweeps and to the collision check here).
#include <memory>
#include <optional>
#include <vector>

#include "core/nav/global_costmap.hpp"
#include "core/nav/local_costmap.hpp"
#include "core/nav/mission_executor.hpp"
#include "robot/sim/sim_world.hpp"

namespace sitewalk::robot::sim::test {

struct ScriptedWorker {
    Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();
    double start_s = 0;    // simulated seconds after the run starts
    double speed = 0.6;    // m/s, a slow walk
    double radius = 0.25;  // m
    Eigen::Vector2d positionAt(double t) const;
};

struct NavSimOptions {
    std::string scene = "A";
    std::uint64_t seed = 1;
    core::nav::ExecutorConfig executor;
    std::optional<ScriptedWorker> worker;
};

class NavSim {
public:
    explicit NavSim(NavSimOptions options);
    ~NavSim();

    // The scene's route as a mission (face -> use_yaw, dwell -> a short pause).
    core::nav::Mission sceneRouteMission() const;
    // One 50 ms control cycle.
    void tick();
    // Ticks until the mission ends or `seconds` of simulated time pass.
    void runFor(double seconds);

    core::nav::MissionExecutor& executor() { return exec_; }
    SimWorld& world() { return *world_; }
    const Scene& scene() const { return *scene_; }
    const core::nav::Costmap2D& globalCostmap() const { return global_; }
    double elapsed() const { return elapsed_; }
    core::Pose2 pose() const { return world_->gtPlanar(); }
    int count(core::nav::MissionEvent::Type t) const;
    const std::vector<core::nav::MissionEvent>& events() const { return events_; }

    bool localization_ok = true;  // false: the executor gets no pose (SLAM lost track)
    // Outcomes.
    bool collided_with_scene = false;
    bool collided_with_worker = false;
    Eigen::Vector2d collision_at = Eigen::Vector2d::Zero();
    double min_worker_gap = 1e9;       // m between the footprint and the worker
    double max_speed_while_lost = 0;   // m/s commanded while localization was lost
    double max_speed = 0;              // m/s of the true robot
    int stops_near_worker = 0;         // control cycles standing still with the worker close

private:
    void onSweep(const LidarSweep& sweep);

    NavSimOptions options_;
    std::shared_ptr<const Scene> scene_;
    std::unique_ptr<SimWorld> world_;
    core::nav::Costmap2D global_;
    core::nav::Costmap2D truth_;
    core::nav::LocalCostmap local_;
    core::nav::MissionExecutor exec_;
    std::optional<LidarSweep> pending_sweep_;
    std::vector<core::nav::MissionEvent> events_;
    double elapsed_ = 0;
    core::Pose2 last_pose_;
};

}  // namespace sitewalk::robot::sim::test
