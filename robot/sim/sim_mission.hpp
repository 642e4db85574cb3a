#pragma once
// SimMission: one headless inspection walk on the simulator. The robot follows the scene's
// route (RouteFollower, or any MotionDriver given), the camera captures frames as it walks,
// and every frame goes to the frame sinks: the CLI's store writer and, later, the AI
// pipeline. Each LiDAR sweep goes to the driver (MotionDriver::onSweep) before its next
// update, and the summary says honestly how the walk ended (the driver's DriveOutcome: which
// waypoints were reached, why it gave up). Runs on the caller's thread, as fast as possible or paced to `speedup` x real
// time. Not thread-safe; cancel from another thread with cancel().
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "robot/sim/motion_driver.hpp"
#include "robot/sim/route_follower.hpp"
#include "robot/sim/sim_world.hpp"

namespace sitewalk::robot::sim {

struct MissionConfig {
    SimConfig sim;                   // camera is forced on
    FollowerConfig follower;
    double control_hz = 20;
    double max_duration_s = 1800;    // simulated seconds
    double speedup = 0;              // 0: as fast as possible; else x real time
    double settle_s = 1.0;           // stand before walking (first frames from the start)
};

// Why the walk ended.
enum class MissionEnd { RouteCompleted, NavigationFailed, TimeLimit, Cancelled };
const char* toString(MissionEnd e);

struct MissionSummary {
    int frames = 0;
    int unsafe_frames = 0;                       // ground truth
    std::map<std::string, int> hazard_frames;    // hazard id -> frames that show it
    std::vector<std::string> hazards_never_seen;
    double sim_seconds = 0;
    double wall_seconds = 0;
    double distance_m = 0;
    double battery_used_percent = 0;
    bool route_completed = false;                // every waypoint reached (not just "the driver stopped")
    bool cancelled = false;
    MissionEnd end = MissionEnd::TimeLimit;
    std::string failure;                         // plain words when navigation gave up
    std::vector<WaypointOutcome> waypoints;      // reached_at_s: seconds since the mission started
    int waypoints_reached = 0;
};

class SimMission {
public:
    // The per-frame hook: store writers, the AI pipeline. Called in capture order.
    using FrameSink = std::function<void(const SimCameraFrame&)>;
    // Progress 0..1 and a status line; called about once per simulated second.
    using Progress = std::function<void(double progress, const std::string& status)>;

    // Throws std::runtime_error when no X display can be opened for the camera.
    SimMission(std::shared_ptr<const Scene> scene, MissionConfig cfg);
    void setDriver(std::unique_ptr<MotionDriver> driver) { driver_ = std::move(driver); }
    void addFrameSink(FrameSink sink) { sinks_.push_back(std::move(sink)); }
    // Each LiDAR sweep, before the driver gets it (localization that runs whatever drives).
    void addSweepSink(std::function<void(const LidarSweep&)> sink) { sweep_sinks_.push_back(std::move(sink)); }
    void setProgress(Progress p) { progress_ = std::move(p); }
    void cancel() { cancel_ = true; }

    MissionSummary run();
    SimWorld& world() { return *world_; }

private:
    MissionConfig cfg_;
    std::unique_ptr<SimWorld> world_;
    std::unique_ptr<MotionDriver> driver_;
    std::vector<FrameSink> sinks_;
    std::vector<std::function<void(const LidarSweep&)>> sweep_sinks_;
    Progress progress_;
    std::atomic<bool> cancel_{false};
};

}  // namespace sitewalk::robot::sim
