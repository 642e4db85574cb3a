// The CLI's mission as the runtime runs it, on simulated scene A: the route walked with SLAM
// mapping as it goes, frames stored with the pose SLAM estimated (the truth apart, in its own
// table), and the SLAM map left in the inspection's maps/.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include "robot/sim/camera_renderer.hpp"
#include "runtime/headless_mission.hpp"

using namespace sitewalk;
namespace fs = std::filesystem;

namespace {
struct TempDir {
    fs::path path = fs::temp_directory_path() / ("sitewalk_runtime_" + std::to_string(::getpid()));
    TempDir() { fs::remove_all(path); }
    ~TempDir() { fs::remove_all(path); }
};
}  // namespace

TEST(HeadlessMission, scene_a_stores_frames_with_the_slam_pose_the_truth_apart_and_the_map_in_maps) {
    if (auto why = robot::sim::CameraRenderer::displayProblem()) FAIL() << *why;
    int argc = 1;
    char arg0[] = "test";
    char* argv[] = {arg0, nullptr};
    QCoreApplication app(argc, argv);
    TempDir tmp;
    runtime::HeadlessMissionOptions o;
    o.scene = "A";
    o.seed = 1;
    o.fps = 0.5;
    o.max_seconds = 600;
    o.navigation = runtime::HeadlessNavigation{runtime::NavLocalization::Slam, true, std::nullopt};
    runtime::HeadlessMission run(tmp.path / "insp", o);
    const runtime::HeadlessMissionResult r = run.run();

    EXPECT_TRUE(r.walk.route_completed) << r.walk.failure;
    EXPECT_EQ(r.walk.waypoints_reached, static_cast<int>(r.walk.waypoints.size()));
    ASSERT_TRUE(r.navigation);
    EXPECT_EQ(r.navigation->collision_cycles, 0);
    EXPECT_TRUE(r.map_error.empty()) << r.map_error;

    core::InspectionStore& store = run.store();
    const auto frames = store.frames();
    ASSERT_EQ(static_cast<int>(frames.size()), r.walk.frames);
    ASSERT_GT(frames.size(), 20u);
    const auto truths = store.frameTruths();
    ASSERT_EQ(truths.size(), frames.size()) << "every simulated frame keeps its truth, apart";
    // The camera's first frame (t = 0) comes before SLAM's first sweep (0.1 s later): it waits
    // for that sweep's pose, so every frame has SLAM's.
    std::size_t first_posed = 0;
    while (first_posed < frames.size() && !frames[first_posed].pose) ++first_posed;
    EXPECT_EQ(first_posed, 0u);
    EXPECT_EQ(r.frames_without_pose, 0);
    double squared = 0;
    int compared = 0;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        EXPECT_EQ(truths[i].frame_id, frames[i].id);
        ASSERT_TRUE(truths[i].pose);
        if (i < first_posed) continue;
        ASSERT_TRUE(frames[i].pose) << "frame " << i << " has no pose: SLAM lost the robot";
        // The stored pose is SLAM's, not the truth: equal only within SLAM's error.
        const double e = (frames[i].pose->translation() - truths[i].pose->translation()).norm();
        EXPECT_LT(e, 0.15) << "frame " << i;
        squared += e * e;
        ++compared;
    }
    const double rms = std::sqrt(squared / compared);
    EXPECT_LT(rms, 0.05);
    EXPECT_NEAR(rms, r.pose_error.rms, 1e-9);
    EXPECT_EQ(compared, r.pose_error.frames);
    std::printf("[ runtime ] scene A headless: %d frames, stored pose vs truth RMS %.4f m, max %.4f m\n", compared, rms,
                r.pose_error.max);
    EXPECT_GT(rms, 0.0) << "a stored pose equal to the truth to the last digit is the truth, not SLAM's";

    // The map, on disk and in the store.
    EXPECT_TRUE(fs::is_regular_file(store.dir() / "maps" / "map.pcd"));
    EXPECT_TRUE(fs::is_regular_file(store.dir() / "maps" / "map.bt"));
    EXPECT_GT(fs::file_size(store.dir() / "maps" / "map.pcd"), 10000u);
    int points = 0;
    for (const auto& f : store.mapFiles()) points += f.kind == core::MapFileKind::PointsPcd;
    EXPECT_EQ(points, 1);
    // The floor grid in the map_server format, recorded for the reports' floor plan.
    EXPECT_TRUE(fs::is_regular_file(store.dir() / "maps" / "map.yaml"));
    EXPECT_EQ(store.latestMapFile(core::MapFileKind::GridPgm).filename(), "map.pgm");
    EXPECT_EQ(store.info().source_kind, core::SourceKind::Simulator);
    EXPECT_EQ(frames.front().source, "sim:A");
}
