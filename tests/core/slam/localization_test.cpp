// Localization mode on a saved corridor map: a kidnap (the robot teleported elsewhere on the
// map) is noticed, the robot is found again on the saved map, and the map is not changed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <cstdio>
#include <iterator>
#include <map>
#include <unistd.h>

#include "core/slam/slam_system.hpp"
#include "synthetic_scene.hpp"

namespace sitewalk::core::slam {
namespace {

using test::ScanPattern;
using test::SyntheticScene;

std::string fileBytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class CorridorLocalization : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() / ("sitewalk_loc_test_" + std::to_string(::getpid()));
        // Map the first 32 m of the corridor loop: along the bottom, round the corner, up the side
        SlamConfig cfg;
        cfg.grid.floor_z = -0.45;
        mapper_ = std::make_unique<SlamSystem>(cfg);
        for (int k = 0; k < 320; ++k) {
            const auto u = mapper_->processSweep(test::simulateSweep(scene_, test::corridorTrajectory, 0.1 * k, ScanPattern{}, rng_));
            if (k == 0) world_from_map_ = test::corridorTrajectory(u.stamp.seconds());
        }
        std::string error;
        ASSERT_TRUE(mapper_->saveMap(dir_, &error)) << error;
        for (const char* f : {"map.pcd", "map.bt", "graph.json"}) saved_[f] = fileBytes(dir_ / f);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }

    double poseError(const SlamUpdate& u, const test::Trajectory& truth) const {
        return (u.pose.translation() - (world_from_map_.inverse() * truth(u.stamp.seconds())).translation()).norm();
    }

    // Where the saved map puts the place the robot stands at trajectory time `s` (the map's
    // own drift is not the localization's error)
    double mapError(const SlamUpdate& u, double s) const {
        const auto on_map = mapper_->poseAt(Timestamp::fromSeconds(s));
        return on_map ? (u.pose.translation() - on_map->translation()).norm() : 1e9;
    }

    std::unique_ptr<SlamSystem> mapper_;
    SyntheticScene scene_ = SyntheticScene::corridorLoop();
    std::mt19937 rng_{41};
    std::filesystem::path dir_;
    Pose3 world_from_map_ = Pose3::Identity();
    std::map<std::string, std::string> saved_;
};

TEST_F(CorridorLocalization, a_teleported_robot_is_found_again_on_the_saved_map_which_stays_unchanged) {
    SlamSystem loc;
    std::string error;
    ASSERT_TRUE(loc.loadMap(dir_, &error)) << error;
    const std::uint64_t version = loc.mapVersion();
    const std::size_t points = loc.mapDelta(0).points.size();
    // Tracks from the start of the map
    SlamUpdate u;
    double t = 0;
    for (int k = 0; k < 20; ++k, t += 0.1) u = loc.processSweep(test::simulateSweep(scene_, test::corridorTrajectory, t, ScanPattern{}, rng_));
    EXPECT_EQ(u.state, TrackingState::Ok) << u.note;
    EXPECT_LT(mapError(u, u.stamp.seconds()), 0.1);
    EXPECT_LT(poseError(u, test::corridorTrajectory), 0.3);
    // Teleported 20 s (20 m) further along the loop: up the side corridor, turned a quarter turn
    const double jump = 20.0;
    auto teleported = [&](double s) { return test::corridorTrajectory(s + jump); };
    bool noticed = false, relocalized = false;
    for (int k = 0; k < 40 && !relocalized; ++k, t += 0.1) {
        u = loc.processSweep(test::simulateSweep(scene_, teleported, t, ScanPattern{}, rng_));
        noticed = noticed || u.state == TrackingState::Lost || u.relocalized;
        relocalized = u.relocalized;
    }
    EXPECT_TRUE(noticed) << "the kidnap was never reported";
    ASSERT_TRUE(relocalized) << u.note;
    for (int k = 0; k < 10; ++k, t += 0.1) u = loc.processSweep(test::simulateSweep(scene_, teleported, t, ScanPattern{}, rng_));
    EXPECT_EQ(u.state, TrackingState::Ok) << u.note;
    std::printf("found again: %.3f m from the saved map's place, %.3f m from the truth\n",
                mapError(u, u.stamp.seconds() + jump), poseError(u, teleported));
    EXPECT_LT(mapError(u, u.stamp.seconds() + jump), 0.2);
    EXPECT_LT(poseError(u, teleported), 0.4);  // the map itself has drifted a little there
    // The loaded map is the saved one, in memory and on disk
    EXPECT_EQ(loc.mapVersion(), version);
    EXPECT_EQ(loc.mapDelta(0).points.size(), points);
    for (const auto& [name, bytes] : saved_) EXPECT_EQ(fileBytes(dir_ / name), bytes) << name << " changed";
}

}  // namespace
}  // namespace sitewalk::core::slam
