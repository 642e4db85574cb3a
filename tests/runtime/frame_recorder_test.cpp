// The one frame-to-record path: image, believed pose, truth apart, then the sinks.
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "runtime/frame_recorder.hpp"
#include "runtime/inspection_setup.hpp"

using namespace sitewalk;
namespace fs = std::filesystem;

namespace {
fs::path tempDir(const char* name) {
    const fs::path p = fs::temp_directory_path() / (std::string(name) + "_" + std::to_string(::getpid()));
    fs::remove_all(p);
    return p;
}

core::EncodedImage jpeg(double t) {
    core::EncodedImage image;
    image.stamp = core::Timestamp::fromSeconds(t);
    image.width = 4;
    image.height = 2;
    image.bytes = {0xFF, 0xD8, 0xFF, 0xD9};
    return image;
}
}  // namespace

TEST(FrameRecorder, stores_the_believed_pose_keeps_the_truth_apart_and_hands_each_frame_on) {
    const fs::path dir = tempDir("sitewalk_recorder");
    runtime::InspectionSetup setup;
    setup.kind = runtime::SourceKind::Simulator;
    setup.site = "Scene A (simulated)";
    setup.source = "A";
    auto store = runtime::createInspection(dir, setup);
    EXPECT_EQ(store->info().source_kind, core::SourceKind::Simulator);
    EXPECT_EQ(store->info().robot, "Unitree Go2 EDU (simulated)");

    runtime::FrameRecorder recorder(*store, runtime::frameSource(setup.kind, setup.source));
    std::vector<core::Id> handed;
    recorder.addSink([&](const core::FrameRecord& r) { handed.push_back(r.id); });

    const core::Pose3 believed = core::toPose3(core::Pose2{1.0, 2.0, 0.5});
    core::FrameTruth truth;
    truth.pose = core::toPose3(core::Pose2{1.02, 1.99, 0.5});
    truth.label = core::SafetyLabel::Unsafe;
    truth.hazards = {"A4"};
    const core::FrameRecord a = recorder.record(jpeg(1.0), believed, truth);
    const core::FrameRecord b = recorder.record(jpeg(2.0), std::nullopt);  // SLAM not tracking yet

    EXPECT_EQ(handed, (std::vector<core::Id>{a.id, b.id}));
    EXPECT_EQ(recorder.stored(), 2);
    const auto stored = store->frames();
    ASSERT_EQ(stored.size(), 2u);
    EXPECT_EQ(stored[0].index, 0);
    EXPECT_EQ(stored[1].index, 1);
    EXPECT_EQ(stored[0].source, "sim:A");
    ASSERT_TRUE(stored[0].pose);
    EXPECT_TRUE(stored[0].pose->isApprox(believed)) << "the pose the robot believed, not the truth";
    EXPECT_FALSE(stored[1].pose);
    EXPECT_TRUE(fs::is_regular_file(store->dir() / stored[0].image_path));

    const auto t = store->frameTruth(a.id);
    ASSERT_TRUE(t);
    EXPECT_EQ(t->label, core::SafetyLabel::Unsafe);
    EXPECT_EQ(t->hazards, std::vector<std::string>{"A4"});
    ASSERT_TRUE(t->pose);
    EXPECT_NEAR(t->pose->translation().x(), 1.02, 1e-9);
    EXPECT_FALSE(store->frameTruth(b.id)) << "no truth given, none stored";
    store.reset();
    fs::remove_all(dir);
}

TEST(InspectionSetup, names_new_folders_by_time_and_label_and_never_reuses_one) {
    const fs::path parent = tempDir("sitewalk_setup");
    fs::create_directories(parent);
    const fs::path a = runtime::newInspectionFolder(parent, "sim A/../x");
    EXPECT_EQ(a.parent_path(), parent) << "the label cannot leave the folder";
    EXPECT_EQ(a.filename().string().find('/'), std::string::npos);
    EXPECT_NE(a.filename().string().find("sim-A-x"), std::string::npos) << a;
    fs::create_directories(a);
    const fs::path b = runtime::newInspectionFolder(parent, "sim A/../x");
    EXPECT_NE(a, b);
    EXPECT_EQ(runtime::frameSource(runtime::SourceKind::Camera, "USB"), "camera:USB");
    EXPECT_STREQ(runtime::toString(runtime::SourceKind::Go2), "go2");
    fs::remove_all(parent);
}
