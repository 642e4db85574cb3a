// Scan Context, loop verification and the pose graph's robustness, on small synthetic data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/slam/loop_closure.hpp"
#include "core/slam/pose_graph.hpp"
#include "core/slam/scan_context.hpp"
#include "core/slam/slam_system.hpp"
#include "synthetic_scene.hpp"

namespace sitewalk::core::slam {
namespace {

using test::ScanPattern;
using test::SyntheticScene;

Pose3 standing(double x, double y, double yaw_deg) {
    Pose3 T = Pose3::Identity();
    T.linear() = Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(x, y, 0.45);
    return T;
}

Points sweepAt(const SyntheticScene& scene, const Pose3& T, std::mt19937& rng) {
    const PointCloud c = test::simulateSweep(scene, [&](double) { return T; }, 0.0, ScanPattern{}, rng);
    Points out;
    for (const auto& p : c.points) out.push_back(p.cast<double>());
    return voxelDownsample(out, 0.1);
}

TEST(ScanContext, a_turned_sweep_at_the_same_place_matches_and_gives_the_heading_change) {
    std::mt19937 rng(1);
    const SyntheticScene scene = SyntheticScene::room();
    const Pose3 a = standing(-1.0, 0.5, 10), b = standing(-0.8, 0.6, 50);
    const ScanContext da = makeScanContext(levelled(sweepAt(scene, a, rng), a), {});
    const ScanContext db = makeScanContext(levelled(sweepAt(scene, b, rng), b), {});
    const ScanContextMatch m = compareScanContexts(db, da);
    EXPECT_LT(m.distance, 0.2);
    EXPECT_NEAR(m.yaw * 180 / M_PI, 40.0, 9.0);  // one sector is 6 degrees
}

TEST(ScanContext, the_database_ranks_the_same_place_first_among_others) {
    std::mt19937 rng(2);
    const SyntheticScene scene = SyntheticScene::corridorLoop();
    ScanContextDatabase db;
    const std::vector<Pose3> places = {standing(0, -8, 0), standing(13, 0, 90), standing(0, 8, 180), standing(-13, 0, -90),
                                       standing(13, -8, 45)};
    for (std::size_t i = 0; i < places.size(); ++i)
        db.add(static_cast<int>(i), makeScanContext(levelled(sweepAt(scene, places[i], rng), places[i]), {}));
    // Back at place 1, facing the other way
    const Pose3 q = standing(13.2, 0.3, -90);
    const auto found = db.query(makeScanContext(levelled(sweepAt(scene, q, rng), q), {}), [](int) { return true; }, 3);
    ASSERT_FALSE(found.empty());
    EXPECT_EQ(found.front().id, 1);
    EXPECT_NEAR(std::abs(found.front().match.yaw) * 180 / M_PI, 180.0, 9.0);
    // Nothing matches a place that was never seen when only unrelated places are allowed
    const auto none = db.query(makeScanContext(levelled(sweepAt(scene, q, rng), q), {}), [](int id) { return id == 4; }, 3);
    for (const auto& c : none) EXPECT_GT(c.match.distance, found.front().match.distance);
}

// Keyframes around the corridor loop at known poses; the graph holds them with drift.
struct LoopFixture {
    std::vector<Keyframe> keyframes;
    PoseGraph graph;
    std::vector<Pose3> truth;
};

LoopFixture corridorKeyframes(const std::vector<double>& times, double yaw_drift_per_m, std::mt19937& rng) {
    LoopFixture f;
    const SyntheticScene scene = SyntheticScene::corridorLoop();
    double path = 0;
    Pose3 drift = Pose3::Identity();
    for (std::size_t i = 0; i < times.size(); ++i) {
        const Pose3 T = test::corridorTrajectory(times[i]);
        if (i) {
            const double step = (T.translation() - f.truth.back().translation()).norm();
            path += step;
            drift.linear() = Eigen::AngleAxisd(yaw_drift_per_m * path, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        }
        f.truth.push_back(T);
        Keyframe k;
        k.id = static_cast<int>(i);
        k.path_length = path;
        k.cloud = sweepAt(scene, T, rng);
        f.keyframes.push_back(std::move(k));
        f.graph.addNode(drift * T);
    }
    return f;
}

std::vector<LoopCheck> checkAll(const LoopFixture& f) {
    LoopDetector det(LoopConfig{}, PlaceConfig{});
    for (int i = 0; i + 1 < static_cast<int>(f.keyframes.size()); ++i)
        det.remember(i, det.describe(f.keyframes[static_cast<std::size_t>(i)].cloud, f.graph.pose(i)));
    const int cur = static_cast<int>(f.keyframes.size()) - 1;
    std::vector<LoopCheck> out;
    for (const auto& c : det.candidates(f.keyframes, f.graph, cur, det.describe(f.keyframes.back().cloud, f.graph.pose(cur))))
        out.push_back(det.verify(f.keyframes, f.graph, cur, c));
    return out;
}

TEST(LoopDetector, a_loop_in_a_featureless_corridor_is_not_trusted_because_icp_can_slide) {
    std::mt19937 rng(5);
    const double lap = test::corridorLoopDuration();
    // Mid-corridor, far from corners: walls, floor and ceiling say nothing along it
    const LoopFixture f = corridorKeyframes({0.0, 0.5, 1.0, 20.0, 40.0, lap - 0.6}, 0.002, rng);
    const auto checks = checkAll(f);
    ASSERT_FALSE(checks.empty());
    for (const auto& c : checks) EXPECT_NE(c.verdict, LoopVerdict::Accepted) << c.candidate.target;
    EXPECT_TRUE(std::any_of(checks.begin(), checks.end(), [](const LoopCheck& c) { return c.verdict == LoopVerdict::Degenerate; }));
}

TEST(LoopDetector, finds_and_verifies_a_loop_despite_drift_and_measures_the_true_relative_pose) {
    std::mt19937 rng(3);
    const double lap = test::corridorLoopDuration();
    // At a corner: walls both ways pin the match down
    LoopFixture f = corridorKeyframes({11.5, 12.0, 12.5, 30.0, 50.0, lap + 12.2}, 0.002, rng);
    LoopDetector det(LoopConfig{}, PlaceConfig{});
    for (int i = 0; i + 1 < static_cast<int>(f.keyframes.size()); ++i)
        det.remember(i, det.describe(f.keyframes[static_cast<std::size_t>(i)].cloud, f.graph.pose(i)));
    const int cur = static_cast<int>(f.keyframes.size()) - 1;
    const auto cands = det.candidates(f.keyframes, f.graph, cur, det.describe(f.keyframes.back().cloud, f.graph.pose(cur)));
    ASSERT_FALSE(cands.empty());
    bool verified = false;
    for (const auto& c : cands) {
        const LoopCheck check = det.verify(f.keyframes, f.graph, cur, c);
        if (check.verdict != LoopVerdict::Accepted) continue;
        verified = true;
        const Pose3 true_rel = f.truth[static_cast<std::size_t>(c.target)].inverse() * f.truth.back();
        EXPECT_LT((check.measurement.translation() - true_rel.translation()).norm(), 0.08);
        EXPECT_GT(check.overlap, 0.3);
    }
    EXPECT_TRUE(verified);
}

TEST(LoopDetector, a_loop_that_moves_the_estimate_more_than_odometry_can_drift_is_inconsistent) {
    std::mt19937 rng(4);
    const double lap = test::corridorLoopDuration();
    LoopFixture f = corridorKeyframes({11.5, 12.0, 12.5, 30.0, 50.0, lap + 12.2}, 0.0, rng);
    // The estimate says we are 1.5 m from where the loop puts us: over the gate
    const int cur = static_cast<int>(f.keyframes.size()) - 1;
    LoopConfig cfg;
    cfg.drift_floor_t = 0.2;
    cfg.drift_rate_t = 0.0;  // no drift allowed at all
    LoopDetector det(cfg, PlaceConfig{});
    LoopCandidate c;
    c.target = 0;
    // A true guess the ICP will confirm, but the graph is told the robot is elsewhere
    c.guess = f.truth[0].inverse() * f.truth.back();
    Pose3 moved = f.graph.pose(cur);
    moved.translation() += Eigen::Vector3d(1.5, 0, 0);
    f.graph.setPose(cur, moved);
    const LoopCheck check = det.verify(f.keyframes, f.graph, cur, c);
    EXPECT_EQ(check.verdict, LoopVerdict::Inconsistent);
    EXPECT_NEAR(check.correction_t, 1.5, 0.1);
    // Across a lost stretch the same loop is allowed
    EXPECT_EQ(det.verify(f.keyframes, f.graph, cur, c, false).verdict, LoopVerdict::Accepted);
}

// 30 m out and 30 m back in 0.5 m steps, with odometry that turns 0.07 degrees too much per metre.
struct DriftChain {
    PoseGraph graph;
    std::vector<Pose3> truth;
};

Matrix6d info(double st, double sr) {
    Matrix6d I = Matrix6d::Zero();
    I.diagonal() << Eigen::Vector3d::Constant(1 / (st * st)), Eigen::Vector3d::Constant(1 / (sr * sr));
    return I;
}

DriftChain outAndBack(int n_out) {
    DriftChain c;
    Pose3 T = Pose3::Identity(), est = Pose3::Identity();
    Pose3 step_fwd = Pose3::Identity();
    step_fwd.translation() = Eigen::Vector3d(0.5, 0, 0);
    Pose3 turn = Pose3::Identity();
    turn.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    Pose3 bias = Pose3::Identity();
    bias.linear() = Eigen::AngleAxisd(0.0006, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    c.truth.push_back(T);
    c.graph.addNode(est);
    for (int i = 1; i <= 2 * n_out + 1; ++i) {
        const Pose3 step = i == n_out + 1 ? turn : step_fwd;
        T = T * step;
        const Pose3 measured = step * bias;
        est = est * measured;
        c.truth.push_back(T);
        c.graph.addNode(est);
        c.graph.addEdge({i - 1, i, measured, info(0.02, 0.005), false, true});
    }
    return c;
}

TEST(PoseGraph, a_right_loop_with_a_metre_of_drift_closes_it) {
    DriftChain c = outAndBack(60);  // 30 m out, 30 m back: ends ~1.2 m off
    const int last = static_cast<int>(c.graph.size()) - 1;
    ASSERT_GT((c.graph.pose(last).translation() - c.truth.back().translation()).norm(), 0.8);
    c.graph.addEdge({0, last, c.truth[0].inverse() * c.truth.back(), info(0.05, 0.01), true, true});
    const auto report = c.graph.optimize();
    EXPECT_EQ(report.rejected_loops, 0);
    EXPECT_TRUE(c.graph.edges().back().active);
    EXPECT_LT((c.graph.pose(last).translation() - c.truth.back().translation()).norm(), 0.1);
}

TEST(PoseGraph, an_injected_wrong_loop_is_rejected_while_right_loops_close) {
    DriftChain c = outAndBack(60);
    const int last = static_cast<int>(c.graph.size()) - 1;
    // Right loops: the way back passes the way out (node k out <-> node last - k back)
    for (int k : {0, 10, 20})
        c.graph.addEdge({k, last - k, c.truth[static_cast<std::size_t>(k)].inverse() * c.truth[static_cast<std::size_t>(last - k)],
                         info(0.05, 0.01), true, true});
    // Wrong: a look-alike corridor stretch 4 m away, taken for the same place
    Pose3 wrong = c.truth[30].inverse() * c.truth[static_cast<std::size_t>(last - 38)];
    wrong.translation() += Eigen::Vector3d(4.0, 0.0, 0);
    c.graph.addEdge({30, last - 38, wrong, info(0.05, 0.01), true, true});
    const auto report = c.graph.optimize();
    EXPECT_EQ(report.rejected_loops, 1);
    EXPECT_FALSE(c.graph.edges().back().active);
    for (std::size_t e = c.graph.edges().size() - 4; e + 1 < c.graph.edges().size(); ++e) EXPECT_TRUE(c.graph.edges()[e].active);
    double worst = 0;
    for (std::size_t i = 0; i < c.truth.size(); ++i)
        worst = std::max(worst, (c.graph.pose(static_cast<int>(i)).translation() - c.truth[i].translation()).norm());
    EXPECT_LT(worst, 0.15);
}

// The corridor's end: 10 m out, back, then an in-place turn whose odometry loses 9 degrees of
// heading (as LiDAR odometry does in turns). Keyframe edges carry SlamSystem's information,
// weaker the more the edge turns; the right loop that undoes the turn's heading error is kept.
TEST(PoseGraph, a_right_loop_that_undoes_an_in_place_turns_heading_error_is_kept) {
    SlamConfig sc;
    auto edgeInfo = [&](const Pose3& m) {
        const double turn = Eigen::AngleAxisd(m.rotation()).angle();
        return info(sc.odom_sigma_t + sc.odom_sigma_t_per_rad * turn, sc.odom_sigma_r + sc.odom_sigma_r_per_rad * turn);
    };
    PoseGraph g;
    std::vector<Pose3> truth{Pose3::Identity()};
    Pose3 est = Pose3::Identity();
    g.addNode(est);
    auto step = [&](double forward, double turn, double heading_error) {
        Pose3 t = Pose3::Identity();
        t.translation() = Eigen::Vector3d(forward, 0, 0);
        t.linear() = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        Pose3 m = t;
        m.linear() = Eigen::AngleAxisd(turn + heading_error, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        truth.push_back(truth.back() * t);
        est = est * m;
        const int i = g.addNode(est);
        g.addEdge({i - 1, i, m, edgeInfo(m), false, true});
    };
    for (int i = 0; i < 20; ++i) step(0.5, 0, 0);
    for (int i = 0; i < 8; ++i) step(0, M_PI / 8, 0);  // the far end's turn, tracked well
    for (int i = 0; i < 20; ++i) step(0.5, 0, 0);
    for (int i = 0; i < 8; ++i) step(0, M_PI / 8, -0.157 / 8);  // 9 degrees lost in the last turn
    const int last = static_cast<int>(g.size()) - 1;
    auto loop = [&](int a, int b) {
        g.addEdge({a, b, truth[static_cast<std::size_t>(a)].inverse() * truth[static_cast<std::size_t>(b)],
                   info(sc.loop_sigma_t, sc.loop_sigma_r), true, true});
    };
    for (int k = 2; k <= 18; k += 4) loop(k, 56 - k - 8);  // the way back passes the way out
    loop(0, last);
    g.optimize();
    EXPECT_TRUE(g.edges().back().active);
    const Pose3 d = truth.back().inverse() * g.pose(last);
    EXPECT_LT(Eigen::AngleAxisd(d.rotation()).angle(), 0.02);
    EXPECT_LT(d.translation().norm(), 0.05);
}

}  // namespace
}  // namespace sitewalk::core::slam
