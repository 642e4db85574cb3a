#include "core/nav/recovery.hpp"

namespace sitewalk::core::nav {

namespace {
constexpr RecoveryBehavior kLadder[] = {RecoveryBehavior::Replan, RecoveryBehavior::ClearCostmaps,
                                         RecoveryBehavior::Spin, RecoveryBehavior::Wait, RecoveryBehavior::BackUp};
}

const char* toString(RecoveryBehavior b) {
    switch (b) {
        case RecoveryBehavior::Replan: return "replan";
        case RecoveryBehavior::ClearCostmaps: return "clear costmaps";
        case RecoveryBehavior::Spin: return "spin";
        case RecoveryBehavior::Wait: return "wait";
        case RecoveryBehavior::BackUp: return "back up";
    }
    return "?";
}

bool onlyHelpsTransientBlocks(RecoveryBehavior b) {
    return b == RecoveryBehavior::Spin || b == RecoveryBehavior::BackUp || b == RecoveryBehavior::Wait;
}

std::optional<RecoveryBehavior> RecoveryLadder::next() {
    if (attempts_ >= maxAttempts()) return std::nullopt;
    return kLadder[attempts_++ % 5];
}

}  // namespace sitewalk::core::nav
