#include "robot/go2/motion_keeper.hpp"

#include <algorithm>

namespace sitewalk::robot::go2 {

void MotionKeeper::command(const VelocityCommand& cmd, core::Timestamp now) {
    // A fresh or changed command goes out at once; a repeated one keeps the cadence.
    const bool changed = !held_ || held_->vx != cmd.vx || held_->vy != cmd.vy || held_->yaw_rate != cmd.yaw_rate;
    if (changed) next_send_ = now;
    held_ = cmd;
    last_command_ = now;
}

void MotionKeeper::clear() { held_.reset(); }

MotionKeeper::Step MotionKeeper::tick(core::Timestamp now) {
    if (!held_) return {};
    if (now - last_command_ >= config_.hold_s) {
        held_.reset();
        return {Action::SendStop, {}};
    }
    if (now < next_send_) return {};
    // Keep the cadence; after a stall, restart it from now rather than bursting.
    next_send_ = next_send_ + config_.resend_period_s;
    if (next_send_ <= now) next_send_ = now + config_.resend_period_s;
    return {Action::SendMove, *held_};
}

std::optional<core::Timestamp> MotionKeeper::nextDeadline() const {
    if (!held_) return std::nullopt;
    return std::min(next_send_, last_command_ + config_.hold_s);
}

}  // namespace sitewalk::robot::go2
