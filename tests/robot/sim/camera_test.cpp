#include <gtest/gtest.h>

#include <functional>

#include "robot/sim/camera_renderer.hpp"
#include "robot/sim/scene_loader.hpp"
#include "robot/sim/sim_sequence.hpp"

using namespace sitewalk::robot::sim;

namespace {

// The camera renders through X: without a display these checks would check nothing, so
// they fail and say why (scripts/test.sh runs them under xvfb-run).
#define REQUIRE_DISPLAY()                                                                \
    if (auto why = CameraRenderer::displayProblem()) FAIL() << *why

SimConfig smallCamera(std::uint64_t seed) {
    SimConfig cfg;
    cfg.seed = seed;
    cfg.lidar = false;
    cfg.camera = true;
    cfg.camera_config.width = 320;
    cfg.camera_config.height = 180;
    cfg.camera_config.rate_hz = 2;
    return cfg;
}

std::vector<SimCameraFrame> frames(std::uint64_t seed, double seconds) {
    SimWorld w(loadSceneShared("A"), smallCamera(seed));
    std::vector<SimCameraFrame> out;
    w.setSink({.on_state = {}, .on_sweep = {}, .on_camera = [&](const SimCameraFrame& f) { out.push_back(f); }});
    for (double t = 0; t < seconds; t += 0.05) {
        w.move({0.15, 0, 0.3});
        w.step(0.05);
    }
    return out;
}

}  // namespace

TEST(CameraRenderer, without_a_display_the_message_says_to_use_xvfb) {
    const char* saved = std::getenv("DISPLAY");
    const std::string keep = saved ? saved : "";
    unsetenv("DISPLAY");
    const auto why = CameraRenderer::displayProblem();
    if (!keep.empty()) setenv("DISPLAY", keep.c_str(), 1);
    ASSERT_TRUE(why.has_value());
    EXPECT_NE(why->find("xvfb-run"), std::string::npos);
}

TEST(CameraRenderer, renders_jpeg_frames_at_the_configured_rate_with_ground_truth) {
    REQUIRE_DISPLAY();
    const auto f = frames(5, 2.0);
    ASSERT_EQ(f.size(), 5u);  // t = 0, 0.5, 1, 1.5, 2
    for (const auto& fr : f) {
        ASSERT_GT(fr.frame.image.bytes.size(), 1000u);
        EXPECT_EQ(fr.frame.image.bytes[0], 0xFF);
        EXPECT_EQ(fr.frame.image.bytes[1], 0xD8);  // JPEG start-of-image
        EXPECT_EQ(fr.frame.image.width, 320);
        EXPECT_EQ(fr.visible_hazards, HazardVisibility::visibleIds(fr.hazard_views));
        // The camera rides on the base: the same mount in every frame.
        EXPECT_TRUE((fr.gt_base.inverse() * fr.gt_camera).isApprox(f.front().gt_base.inverse() * f.front().gt_camera, 1e-9));
    }
    // The robot turns, so the view changes.
    EXPECT_NE(f.front().frame.image.bytes, f.back().frame.image.bytes);
}

TEST(CameraRenderer, same_seed_gives_the_same_image_bytes) {
    REQUIRE_DISPLAY();
    const auto a = frames(9, 1.0), b = frames(9, 1.0);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(std::hash<std::string>()(std::string(a[i].frame.image.bytes.begin(), a[i].frame.image.bytes.end())),
                  std::hash<std::string>()(std::string(b[i].frame.image.bytes.begin(), b[i].frame.image.bytes.end())))
            << "frame " << i;
        EXPECT_EQ(a[i].visible_hazards, b[i].visible_hazards);
    }
}
