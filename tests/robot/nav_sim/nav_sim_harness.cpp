#include "tests/robot/nav_sim/nav_sim_harness.hpp"

#include <cmath>

#include "core/nav/footprint.hpp"
#include "robot/sim/scene_loader.hpp"
#include "robot/sim/scene_occupancy.hpp"
#include "robot/sim/sim_sequence.hpp"

namespace sitewalk::robot::sim::test {

using namespace core::nav;

namespace {

constexpr double kControlDt = 0.05;

// A lighter LiDAR than the Helios-32: the beams that see the body's height band, 1 degree
// apart. Enough for a local costmap, and it keeps the tests fast.
LidarConfig navLidar() {
    LidarConfig c;
    c.elevations_deg = {-30, -24, -19, -15, -12, -9, -7, -5, -3, -1, 1, 4};
    c.columns = 360;
    return c;
}

// Distance from a point to the footprint rectangle at `pose` (0 inside).
double gapToFootprint(const Footprint& fp, const core::Pose2& pose, const Eigen::Vector2d& p) {
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    const double dx = p.x() - pose.x, dy = p.y() - pose.y;
    const double bx = std::abs(c * dx + s * dy) - 0.5 * fp.length, by = std::abs(-s * dx + c * dy) - 0.5 * fp.width;
    return std::hypot(std::max(bx, 0.0), std::max(by, 0.0));
}

Costmap2D rawCostmap(const core::slam::OccupancyGrid& g) { return costmapFromOccupancy(g); }

}  // namespace

Eigen::Vector2d ScriptedWorker::positionAt(double t) const {
    const double len = (to - from).norm();
    const double d = std::clamp((t - start_s) * speed, 0.0, len);
    return len > 0 ? Eigen::Vector2d(from + (to - from) * (d / len)) : from;
}

NavSim::NavSim(NavSimOptions options)
    : options_(std::move(options)), scene_(loadSceneShared(options_.scene)), exec_(options_.executor) {
    SimConfig cfg;
    cfg.seed = options_.seed;
    cfg.lidar_config = navLidar();
    cfg.limits.linear = std::max(0.15, options_.executor.controller.max_linear);
    cfg.limits.yaw_rate = std::max(1.0, options_.executor.controller.max_yaw_rate);
    world_ = std::make_unique<SimWorld>(scene_, cfg);
    world_->setSink({.on_state = {}, .on_sweep = [this](const LidarSweep& s) { onSweep(s); }, .on_camera = {}});
    global_ = GlobalCostmapBuilder().build(sceneOccupancy(*scene_, 0.05));
    truth_ = rawCostmap(sceneOccupancy(*scene_, 0.025));
    last_pose_ = world_->gtPlanar();
}

NavSim::~NavSim() = default;

Mission NavSim::sceneRouteMission() const {
    Mission m;
    m.name = "scene " + scene_->id + " route";
    for (const RouteWaypoint& w : scene_->route) {
        Waypoint wp{w.pose, w.face, {}, {}};
        if (w.dwell_s > 0) wp.actions.push_back(WaypointAction::pause(std::min(w.dwell_s, 0.5)));
        m.waypoints.push_back(wp);
    }
    return m;
}

void NavSim::onSweep(const LidarSweep& sweep) { pending_sweep_ = sweep; }

void NavSim::tick() {
    world_->step(kControlDt);
    elapsed_ += kControlDt;
    const core::Pose2 pose = world_->gtPlanar();
    const std::optional<Eigen::Vector2d> worker =
        options_.worker ? std::optional(options_.worker->positionAt(elapsed_)) : std::nullopt;

    if (pending_sweep_) {
        LidarSweep& s = *pending_sweep_;
        const core::Pose3 ext = world_->lidarExtrinsic();
        const core::Pose3 start = s.gt_base_start * ext, end = s.gt_base_end * ext;
        if (worker) {
            // The worker as the LiDAR would see them: the near half of a 1.7 m cylinder.
            const Eigen::Vector3d sensor = end.translation();
            const Eigen::Vector2d toward = (sensor.head<2>() - *worker).normalized();
            const double base = std::atan2(toward.y(), toward.x());
            const core::Pose3 inv = end.inverse();
            for (double a = -M_PI / 2; a <= M_PI / 2; a += 0.08)
                for (double z = 0.1; z <= 1.7; z += 0.1) {
                    const Eigen::Vector2d p = *worker + options_.worker->radius *
                                                            Eigen::Vector2d(std::cos(base + a), std::sin(base + a));
                    const Eigen::Vector3d q = inv * Eigen::Vector3d(p.x(), p.y(), scene_->floor_z.value_or(0) + z);
                    s.cloud.points.push_back(q.cast<float>());
                }
            // Seen at the end of the sweep (the pose `inv` came from).
            float t_end = 0;
            for (float t : s.cloud.time_offset) t_end = std::max(t_end, t);
            if (!s.cloud.time_offset.empty()) s.cloud.time_offset.resize(s.cloud.points.size(), t_end);
            if (!s.cloud.intensity.empty()) s.cloud.intensity.resize(s.cloud.points.size(), 0.5f);
            if (!s.cloud.ring.empty()) s.cloud.ring.resize(s.cloud.points.size(), 0);
        }
        local_.update(s.cloud, start, end, pose, scene_->floor_z.value_or(0));
        pending_sweep_.reset();
    }

    ExecutorInput in;
    in.now = world_->now();
    if (localization_ok) in.pose = pose;
    in.global = &global_;
    in.local = &local_.costmap();
    const ExecutorOutput out = exec_.tick(in);
    for (const MissionEvent& e : out.events) {
        if (e.type == MissionEvent::Type::ClearCostmaps) local_.clear();
        events_.push_back(e);
    }
    world_->move({out.cmd.vx, out.cmd.vy, out.cmd.yaw_rate});
    const double cmd_speed = std::hypot(out.cmd.vx, out.cmd.vy) + std::abs(out.cmd.yaw_rate);
    if (!localization_ok) max_speed_while_lost = std::max(max_speed_while_lost, cmd_speed);
    if (worker && exec_.phase() == MissionPhase::Following && std::hypot(out.cmd.vx, out.cmd.vy) < 1e-6 &&
        (*worker - Eigen::Vector2d(pose.x, pose.y)).norm() < 1.5)
        ++stops_near_worker;

    // Outcomes against the truth.
    const Footprint fp;
    max_speed = std::max(max_speed, last_pose_.distanceTo(pose) / kControlDt);
    last_pose_ = pose;
    if (!collided_with_scene && footprintCollides(truth_, fp, pose)) {
        collided_with_scene = true;
        collision_at = {pose.x, pose.y};
    }
    if (worker) {
        const double gap = gapToFootprint(fp, pose, *worker) - options_.worker->radius;
        min_worker_gap = std::min(min_worker_gap, gap);
        if (gap <= 0 && !collided_with_worker) {
            collided_with_worker = true;
            collision_at = {pose.x, pose.y};
        }
    }
}

void NavSim::runFor(double seconds) {
    const double until = elapsed_ + seconds;
    while (elapsed_ < until && (exec_.state() == MissionState::Running || exec_.state() == MissionState::Paused)) tick();
}

int NavSim::count(MissionEvent::Type t) const {
    int n = 0;
    for (const auto& e : events_) n += e.type == t;
    return n;
}

}  // namespace sitewalk::robot::sim::test
