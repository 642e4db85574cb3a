#pragma once
// Keeps a commanded velocity alive the way the Go2 needs it: Move re-sent at a fixed rate
// while velocity commands keep coming, and one StopMove once none has come for the hold
// time (the robot would otherwise walk on for 1-2 s on its last Move). A plain state
// machine on explicit time stamps; the link's control thread drives it. Not thread-safe.
#include <optional>

#include "core/types/time.hpp"
#include "robot/link/robot_link.hpp"

namespace sitewalk::robot::go2 {

struct MotionKeeperConfig {
    double resend_period_s = 0.05;  // 20 Hz
    double hold_s = 0.25;           // StopMove this long after the last command
};

class MotionKeeper {
public:
    enum class Action { None, SendMove, SendStop };
    struct Step {
        Action action = Action::None;
        VelocityCommand cmd;
    };

    explicit MotionKeeper(MotionKeeperConfig config = {}) : config_(config) {}

    // A new velocity command (already clamped): sent at the next tick.
    void command(const VelocityCommand& cmd, core::Timestamp now);
    // Drops the held velocity without a StopMove (another command took over, or the link
    // is lost and nothing may be sent).
    void clear();
    // What to send now, if anything.
    Step tick(core::Timestamp now);
    bool holding() const { return held_.has_value(); }
    // When tick() next has something to do (for the caller's sleep); empty when idle.
    std::optional<core::Timestamp> nextDeadline() const;

private:
    MotionKeeperConfig config_;
    std::optional<VelocityCommand> held_;
    core::Timestamp last_command_;
    core::Timestamp next_send_;
};

}  // namespace sitewalk::robot::go2
