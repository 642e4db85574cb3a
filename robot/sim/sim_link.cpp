#include "robot/sim/sim_link.hpp"

#include <chrono>

namespace sitewalk::robot::sim {

SimLink::SimLink(std::shared_ptr<const Scene> scene, SimConfig cfg, Clock clock, double speed)
    : scene_(scene), clock_(clock), speed_(speed) {
    limits_ = cfg.limits;
    world_ = std::make_unique<SimWorld>(std::move(scene), std::move(cfg));
    lidar_ext_ = world_->lidarExtrinsic();
    camera_ext_ = world_->cameraExtrinsic();
    latest_ = world_->state();
    latest_.health = LinkHealth::Disconnected;
    gt_pose_ = world_->gtBasePose();
    installSink();
}

SimLink::~SimLink() { disconnect(); }

std::string SimLink::name() const { return "Simulated Go2 (" + scene_->name + ")"; }

void SimLink::installSink() {
    world_->setSink({
        .on_state =
            [this](const RobotState& s) {
                {
                    std::lock_guard lock(mutex_);
                    latest_ = s;
                    gt_pose_ = world_->gtBasePose();
                }
                if (listener_.on_state) listener_.on_state(s);
                if (!battery_warned_ && s.battery_percent >= 0 && s.battery_percent < kBatteryLowPercent) {
                    battery_warned_ = true;
                    if (listener_.on_alarm)
                        listener_.on_alarm("simulated battery low (" + std::to_string(int(s.battery_percent)) +
                                           " %): end the mission and charge");
                }
            },
        .on_sweep =
            [this](const LidarSweep& s) {
                if (listener_.on_sweep) listener_.on_sweep(s.cloud);
                if (sim_sweep_) sim_sweep_(s);
            },
        .on_camera =
            [this](const SimCameraFrame& f) {
                if (listener_.on_camera) listener_.on_camera(f.frame);
                if (sim_camera_) sim_camera_(f);
            },
    });
}

CommandResult SimLink::connect() {
    if (connected_) return CommandResult::success();
    connected_ = true;
    {
        std::lock_guard lock(mutex_);
        latest_.health = LinkHealth::Ok;
    }
    if (clock_ == Clock::RealTime) {
        stop_ = false;
        thread_ = std::thread([this] { loop(); });
    }
    return CommandResult::success();
}

void SimLink::disconnect() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    connected_ = false;
    std::lock_guard lock(mutex_);
    latest_.health = LinkHealth::Disconnected;
}

void SimLink::setListener(Listener listener) { listener_ = std::move(listener); }

void SimLink::setSimSink(std::function<void(const LidarSweep&)> on_sweep,
                         std::function<void(const SimCameraFrame&)> on_camera) {
    sim_sweep_ = std::move(on_sweep);
    sim_camera_ = std::move(on_camera);
}

RobotState SimLink::latestState() const {
    std::lock_guard lock(mutex_);
    return latest_;
}

CommandResult SimLink::enqueue(std::function<CommandResult(SimWorld&)> op, bool needs_standing) {
    if (!connected_) return CommandResult::failure("the simulated robot is not connected");
    std::lock_guard lock(mutex_);
    if (needs_standing) {
        if (latest_.mode == RobotMode::Damping)
            return CommandResult::failure("the robot is damped (emergency stop): use recovery stand first");
        if (latest_.mode == RobotMode::LieDown) return CommandResult::failure("the robot is lying down: stand it up first");
    }
    commands_.push_back(std::move(op));
    return CommandResult::success();
}

void SimLink::drainCommands() {
    std::vector<std::function<CommandResult(SimWorld&)>> ops;
    {
        std::lock_guard lock(mutex_);
        ops.swap(commands_);
    }
    for (auto& op : ops) op(*world_);
}

CommandResult SimLink::move(const VelocityCommand& cmd) {
    const VelocityCommand c = clampToLimits(cmd, limits());
    return enqueue([c](SimWorld& w) { return w.move(c); }, true);
}
CommandResult SimLink::stopMove() { return enqueue([](SimWorld& w) { return w.stopMove(); }, false); }
CommandResult SimLink::standUp() { return enqueue([](SimWorld& w) { return w.standUp(); }, false); }
CommandResult SimLink::standDown() { return enqueue([](SimWorld& w) { return w.standDown(); }, false); }
CommandResult SimLink::balanceStand() { return enqueue([](SimWorld& w) { return w.balanceStand(); }, false); }
CommandResult SimLink::recoveryStand() { return enqueue([](SimWorld& w) { return w.recoveryStand(); }, false); }
CommandResult SimLink::damp() {
    // Works in every state, connected or not: the stop must never be refused.
    std::lock_guard lock(mutex_);
    commands_.insert(commands_.begin(), [](SimWorld& w) { return w.damp(); });
    return CommandResult::success();
}

VelocityLimits SimLink::limits() const {
    std::lock_guard lock(mutex_);
    return limits_;
}

void SimLink::setLimits(const VelocityLimits& l) {
    {
        std::lock_guard lock(mutex_);
        limits_ = l;
    }
    std::lock_guard lock(mutex_);
    commands_.push_back([l](SimWorld& w) {
        w.setLimits(l);
        return CommandResult::success();
    });
}

core::Pose3 SimLink::lidarExtrinsic() const { return lidar_ext_; }
core::Pose3 SimLink::cameraExtrinsic() const { return camera_ext_; }

void SimLink::step(double dt) {
    if (thread_.joinable()) return;
    // Commands reach the robot between physics steps, as they would over the wire.
    const double h = 1.0 / world_->config().physics_hz;
    for (double left = dt; left > 1e-9; left -= h) {
        drainCommands();
        world_->step(std::min(h, left));
    }
}

void SimLink::runUntil(core::Timestamp t) {
    if (t > now()) step(t - now());
}

core::Timestamp SimLink::now() const {
    std::lock_guard lock(mutex_);
    return latest_.stamp;
}

core::Pose3 SimLink::groundTruthPose() const {
    std::lock_guard lock(mutex_);
    return gt_pose_;
}

void SimLink::loop() {
    using clock = std::chrono::steady_clock;
    const double h = 1.0 / world_->config().physics_hz;
    auto wall0 = clock::now();
    double sim_elapsed = 0;
    while (!stop_) {
        const double wall = std::chrono::duration<double>(clock::now() - wall0).count();
        const double goal = wall * speed_;
        if (sim_elapsed >= goal) {
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            continue;
        }
        // Catch up in physics steps; never more than 0.5 s at once, so a slow frame does
        // not make the robot jump.
        int n = 0;
        while (sim_elapsed < goal && n++ < int(0.5 / h) && !stop_) {
            drainCommands();
            world_->step(h);
            sim_elapsed += h;
        }
        if (goal - sim_elapsed > 1.0) {  // far behind (slow machine): drop the backlog
            wall0 = clock::now() - std::chrono::duration_cast<clock::duration>(
                                       std::chrono::duration<double>(sim_elapsed / std::max(1e-3, double(speed_))));
        }
    }
}

}  // namespace sitewalk::robot::sim
