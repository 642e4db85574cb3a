#include "robot/sim/sim_mission.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

namespace sitewalk::robot::sim {

const char* toString(MissionEnd e) {
    switch (e) {
        case MissionEnd::RouteCompleted: return "route_completed";
        case MissionEnd::NavigationFailed: return "navigation_failed";
        case MissionEnd::TimeLimit: return "time_limit";
        case MissionEnd::Cancelled: return "cancelled";
    }
    return "?";
}

SimMission::SimMission(std::shared_ptr<const Scene> scene, MissionConfig cfg) : cfg_(std::move(cfg)) {
    cfg_.sim.camera = true;
    world_ = std::make_unique<SimWorld>(std::move(scene), cfg_.sim);
    driver_ = std::make_unique<RouteFollower>(world_->scene().route, cfg_.follower);
}

MissionSummary SimMission::run() {
    MissionSummary sum;
    const auto wall0 = std::chrono::steady_clock::now();
    const core::Timestamp t0 = world_->now();
    const double battery0 = world_->state().battery_percent;
    world_->setSink({
        .on_state = {},
        .on_sweep =
            [this](const LidarSweep& s) {
                for (auto& sink : sweep_sinks_) sink(s);
                driver_->onSweep(s);
            },
        .on_camera =
            [&](const SimCameraFrame& f) {
                ++sum.frames;
                if (!f.visible_hazards.empty()) ++sum.unsafe_frames;
                for (const auto& id : f.visible_hazards) ++sum.hazard_frames[id];
                for (auto& s : sinks_) s(f);
            },
    });
    const double dt = 1.0 / cfg_.control_hz;
    const core::Timestamp walk_from = t0 + cfg_.settle_s;
    core::Pose2 last = world_->gtPlanar();
    double next_report = 0;
    bool route_done = false;
    core::Timestamp end_at;
    RobotState state = world_->state();
    while (!cancel_) {
        const core::Timestamp now = world_->now();
        if (now - t0 >= cfg_.max_duration_s || (route_done && now >= end_at)) break;
        if (now >= walk_from && !route_done) {
            const MotionDriver::Input in{now, world_->gtPlanar(), &state};
            const VelocityCommand cmd = driver_->update(in);
            if (driver_->finished()) {
                route_done = true;
                end_at = now + 1.0;  // one more look from the end point
                world_->stopMove();
            } else {
                world_->move(cmd);
            }
        }
        world_->step(dt);
        state = world_->state();
        const core::Pose2 p = world_->gtPlanar();
        sum.distance_m += std::hypot(p.x - last.x, p.y - last.y);
        last = p;
        if (progress_ && now - t0 >= next_report) {
            next_report += 1.0;
            progress_(driver_->progress(), driver_->status());
        }
        if (cfg_.speedup > 0) {
            const double sim = world_->now() - t0;
            const auto due = wall0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                         std::chrono::duration<double>(sim / cfg_.speedup));
            std::this_thread::sleep_until(due);
        }
    }
    sum.cancelled = cancel_;
    // Honest: a driver that stopped because it gave up did not complete the route.
    const DriveOutcome outcome = driver_->outcome();
    sum.route_completed = route_done && outcome.succeeded;
    sum.failure = outcome.failure;
    sum.end = sum.route_completed ? MissionEnd::RouteCompleted
              : route_done        ? MissionEnd::NavigationFailed
              : sum.cancelled     ? MissionEnd::Cancelled
                                  : MissionEnd::TimeLimit;
    if (sum.end == MissionEnd::NavigationFailed && sum.failure.empty()) sum.failure = driver_->status();
    for (WaypointOutcome w : outcome.waypoints) {
        if (w.reached) {
            w.reached_at_s -= t0.seconds();
            ++sum.waypoints_reached;
        }
        sum.waypoints.push_back(std::move(w));
    }
    sum.sim_seconds = world_->now() - t0;
    sum.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    sum.battery_used_percent = battery0 - world_->state().battery_percent;
    for (const auto& h : world_->scene().hazards)
        if (!sum.hazard_frames.count(h.id)) sum.hazards_never_seen.push_back(h.id);
    if (progress_) progress_(driver_->progress(), driver_->status());
    return sum;
}

}  // namespace sitewalk::robot::sim
