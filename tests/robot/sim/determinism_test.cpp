#include <gtest/gtest.h>

#include "robot/sim/sim_sequence.hpp"

using namespace sitewalk::robot::sim;

namespace {

std::vector<SequenceSample> run(std::uint64_t seed, int sweeps) {
    SimSequenceConfig cfg;
    cfg.sim.seed = seed;
    cfg.settle_s = 0.2;
    SimSequence seq(loadSceneShared("A"), cfg);
    std::vector<SequenceSample> out;
    while (static_cast<int>(out.size()) < sweeps) {
        auto s = seq.next();
        if (!s) break;
        out.push_back(std::move(*s));
    }
    return out;
}

}  // namespace

TEST(SimSequence, same_seed_gives_the_same_sweeps_and_a_different_seed_does_not) {
    const auto a = run(42, 6), b = run(42, 6), c = run(43, 6);
    ASSERT_EQ(a.size(), 6u);
    ASSERT_EQ(b.size(), 6u);
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].sweep.cloud.size(), b[i].sweep.cloud.size());
        EXPECT_EQ(a[i].sweep.cloud.stamp, b[i].sweep.cloud.stamp);
        EXPECT_TRUE(a[i].sweep.cloud.points == b[i].sweep.cloud.points) << "sweep " << i;
        EXPECT_TRUE(a[i].sweep.gt_base_end.isApprox(b[i].sweep.gt_base_end, 0.0));
        EXPECT_TRUE(a[i].sweep.odom_end.isApprox(b[i].sweep.odom_end, 0.0));
    }
    EXPECT_FALSE(a.back().sweep.cloud.points == c.back().sweep.cloud.points);
}

TEST(SimSequence, walks_the_route_and_hands_out_sweeps_with_ground_truth) {
    SimSequenceConfig cfg;
    cfg.sim.seed = 3;
    cfg.settle_s = 0.2;
    cfg.max_duration_s = 6.0;
    SimSequence seq(loadSceneShared("A"), cfg);
    int n = 0;
    std::size_t states = 0;
    sitewalk::core::Timestamp last;
    while (auto s = seq.next()) {
        ++n;
        states += s->states.size();
        EXPECT_GT(s->sweep.cloud.size(), 20000u);
        EXPECT_TRUE(s->sweep.cloud.hasTimes());
        EXPECT_GT(s->sweep.cloud.stamp, last);
        last = s->sweep.cloud.stamp;
    }
    EXPECT_NEAR(n, 59, 2);  // 10 Hz for ~6 s
    EXPECT_NEAR(double(states), 6.0 * 50, 10);
    EXPECT_TRUE(seq.finished());
    // It walked towards the first waypoint (5, 2.8) from (2, 2).
    const auto end = seq.gtBasePoseAt(last);
    EXPECT_GT(end.translation().x(), 2.4);
    EXPECT_NEAR(seq.gtBasePoseAt(sitewalk::core::Timestamp::fromSeconds(1.0)).translation().x(), 2.0, 1e-6);
}
