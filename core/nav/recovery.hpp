#pragma once
// The recovery ladder when the robot is stuck, in Nav2's order: replan, clear costmaps,
// spin, wait, back up; `max_rounds` times through, then the mission gives up on the waypoint.
#include <optional>

namespace sitewalk::core::nav {

enum class RecoveryBehavior { Replan, ClearCostmaps, Spin, Wait, BackUp };
const char* toString(RecoveryBehavior b);
// Behaviours that only help against something transient (they cannot help when the map
// itself has no way through): spin, wait, back up.
bool onlyHelpsTransientBlocks(RecoveryBehavior b);

struct RecoveryConfig {
    int max_rounds = 1;            // times through the ladder before failing
    double spin_angle = 1.57;      // rad (Nav2's default spin)
    double wait_time = 2.0;        // s
    double backup_distance = 0.15; // m
    double backup_speed = 0.08;    // m/s
    double settle_time = 0.3;      // s after clearing costmaps before replanning (one new sweep)
};

class RecoveryLadder {
public:
    explicit RecoveryLadder(RecoveryConfig config = {}) : config_(config) {}

    const RecoveryConfig& config() const { return config_; }
    // The next behaviour to try, or nothing when all allowed attempts are used.
    std::optional<RecoveryBehavior> next();
    // Progress was made: the next trouble starts from the first rung again.
    void reset() { attempts_ = 0; }
    int attempts() const { return attempts_; }
    int maxAttempts() const { return 5 * config_.max_rounds; }

private:
    RecoveryConfig config_;
    int attempts_ = 0;
};

}  // namespace sitewalk::core::nav
