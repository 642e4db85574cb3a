#include "robot/sim/sim_sequence.hpp"

#include <algorithm>

#include "robot/sim/scene_loader.hpp"

namespace sitewalk::robot::sim {

std::shared_ptr<const Scene> loadSceneShared(const std::string& name_or_path) {
    return std::make_shared<const Scene>(loadSceneByName(name_or_path));
}

SimSequence::SimSequence(std::shared_ptr<const Scene> scene, SimSequenceConfig cfg) : cfg_(std::move(cfg)) {
    cfg_.sim.camera = false;
    world_ = std::make_unique<SimWorld>(std::move(scene), cfg_.sim);
    driver_ = std::make_unique<RouteFollower>(world_->scene().route, cfg_.follower);
    walk_from_ = world_->now() + cfg_.settle_s;
    last_state_ = world_->state();
    world_->setSink({
        .on_state =
            [this](const RobotState& s) {
                states_.push_back(s);
                last_state_ = s;
                truth_.push_back({s.stamp, world_->gtBasePose()});
            },
        .on_sweep = [this](const LidarSweep& s) { pending_ = s; },
        .on_camera = {},
    });
    truth_.push_back({world_->now(), world_->gtBasePose()});
}

std::optional<SequenceSample> SimSequence::next() {
    if (done_) return std::nullopt;
    const double dt = 1.0 / cfg_.control_hz;
    const core::Timestamp limit = world_->config().start_time + cfg_.max_duration_s;
    while (!pending_) {
        const core::Timestamp now = world_->now();
        if (now >= limit || (route_done_ && now >= end_at_)) {
            done_ = true;
            return std::nullopt;
        }
        if (now >= walk_from_ && !route_done_) {
            MotionDriver::Input in{now, core::toPose2(world_->gtBasePose()), &last_state_};
            const VelocityCommand cmd = driver_->update(in);
            if (driver_->finished()) {
                route_done_ = true;
                end_at_ = now + cfg_.tail_s;
                world_->stopMove();
            } else {
                world_->move(cmd);
            }
        }
        world_->step(dt);
    }
    SequenceSample out;
    out.sweep = std::move(*pending_);
    pending_.reset();
    out.states.swap(states_);
    out.progress = driver_->progress();
    return out;
}

core::Pose3 SimSequence::gtBasePoseAt(core::Timestamp t) const {
    if (truth_.empty()) return world_->gtBasePose();
    if (t <= truth_.front().t) return truth_.front().base;
    if (t >= truth_.back().t) return world_->gtBasePoseAt(t);  // recent: the world's finer history
    auto it = std::lower_bound(truth_.begin(), truth_.end(), t,
                               [](const TruthSample& s, core::Timestamp v) { return s.t < v; });
    // Within the world's recent history the physics-rate samples are finer.
    if (world_->now() - t < 9.0) return world_->gtBasePoseAt(t);
    const TruthSample& b = *it;
    const TruthSample& a = *(it - 1);
    const double u = double(t.ns - a.t.ns) / double(std::max<std::int64_t>(1, b.t.ns - a.t.ns));
    return core::interpolate(a.base, b.base, u);
}

}  // namespace sitewalk::robot::sim
