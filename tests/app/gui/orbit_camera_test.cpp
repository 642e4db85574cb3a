#include "app/gui/orbit_camera.hpp"

#include <gtest/gtest.h>

using sitewalk::gui::OrbitCamera;

TEST(OrbitCamera, centre_pixel_ray_hits_the_target_on_the_floor) {
    OrbitCamera cam;
    cam.target = {3, -2, 0};
    const auto p = cam.floorPoint(400, 300, 800, 600);
    ASSERT_TRUE(p.has_value());
    EXPECT_NEAR(p->x(), 3, 1e-6);
    EXPECT_NEAR(p->y(), -2, 1e-6);
}

TEST(OrbitCamera, top_down_maps_pixels_linearly_with_north_up) {
    OrbitCamera cam;
    cam.top_down = true;
    cam.target = {1, 1, 0};
    cam.ortho_half_height = 5;  // 600 px tall view shows 10 m
    const auto top_right = cam.floorPoint(800, 0, 800, 600);
    ASSERT_TRUE(top_right.has_value());
    EXPECT_NEAR(top_right->x(), 1 + 5 * 800.0 / 600.0, 1e-6);
    EXPECT_NEAR(top_right->y(), 6, 1e-6);
}

TEST(OrbitCamera, pixels_above_the_horizon_do_not_reach_the_floor) {
    OrbitCamera cam;
    cam.elevation = 0.1;
    EXPECT_FALSE(cam.floorPoint(400, 0, 800, 600).has_value());
}

TEST(OrbitCamera, orbit_keeps_elevation_above_the_floor) {
    OrbitCamera cam;
    cam.orbit(0, -10000);
    EXPECT_GT(cam.elevation, 0.0);
    EXPECT_GT(cam.eye().z(), cam.target.z());
    cam.orbit(0, 10000);
    EXPECT_LT(cam.elevation, 1.58);
}

TEST(OrbitCamera, zoom_in_moves_the_eye_closer) {
    OrbitCamera cam;
    const double before = (cam.eye() - cam.target).norm();
    cam.zoom(2.0);
    EXPECT_NEAR((cam.eye() - cam.target).norm(), before / 2, 1e-9);
}

TEST(OrbitCamera, pan_moves_the_target_along_the_floor) {
    OrbitCamera cam;
    cam.pan(100, 0, 600);
    EXPECT_GT(cam.target.norm(), 0.1);
    EXPECT_NEAR(cam.target.z(), 0, 1e-9);
}
