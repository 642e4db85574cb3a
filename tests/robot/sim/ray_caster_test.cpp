#include <gtest/gtest.h>

#include <cmath>

#include "robot/sim/lidar_model.hpp"
#include "robot/sim/ray_caster.hpp"
#include "robot/sim/scene_loader.hpp"
#include "test_scenes.hpp"

using namespace sitewalk::robot::sim;
using Eigen::Vector3f;

TEST(RayCaster, hits_a_box_at_its_known_distance) {
    const Scene s = parseScene(test::roomScene(R"({"id": "crate", "kind": "box", "position": [8, 5], "size": [1, 1, 1]})"), "t.json");
    RayCaster rc(s);
    RayCaster::Hit hit;
    ASSERT_TRUE(rc.cast({5, 5, 0.5f}, {1, 0, 0}, 50, hit));
    EXPECT_NEAR(hit.t, 2.5f, 1e-4);  // crate front face at x = 7.5
    EXPECT_EQ(s.objects[std::size_t(hit.object)].id, "crate");
    EXPECT_NEAR(hit.normal.x(), -1.f, 1e-5);
}

TEST(RayCaster, hits_walls_and_floor_and_misses_the_open_sky) {
    const Scene s = parseScene(test::roomScene(), "t.json");
    RayCaster rc(s);
    RayCaster::Hit hit;
    ASSERT_TRUE(rc.cast({5, 5, 1}, {0, -1, 0}, 50, hit));
    EXPECT_NEAR(hit.t, 4.9f, 1e-4);  // south wall inner face at y = 0.1
    ASSERT_TRUE(rc.cast({5, 5, 1}, Vector3f(1, 0, -1).normalized(), 50, hit));
    EXPECT_EQ(hit.object, RayCaster::kFloor);
    EXPECT_NEAR(hit.t, std::sqrt(2.f), 1e-4);
    EXPECT_FALSE(rc.cast({5, 5, 1}, {0, 0, 1}, 50, hit));
    // Respects the range limit.
    EXPECT_FALSE(rc.cast({5, 5, 1}, {0, -1, 0}, 4.0f, hit));
}

TEST(RayCaster, hits_cylinders_and_extrusions_where_they_stand) {
    const Scene s = parseScene(test::roomScene(
        R"({"id": "drum", "kind": "cylinder", "position": [5, 8], "radius": 0.5, "height": 1, "segments": 64},
           {"id": "block", "kind": "extrusion", "position": [2, 5], "polygon": [[-0.5, -0.5], [0.5, -0.5], [0, 0.5]], "height": 2})"),
                                "t.json");
    RayCaster rc(s);
    RayCaster::Hit hit;
    ASSERT_TRUE(rc.cast({5, 5, 0.5f}, {0, 1, 0}, 50, hit));
    EXPECT_NEAR(hit.t, 2.5f, 0.01f);
    EXPECT_EQ(s.objects[std::size_t(hit.object)].id, "drum");
    ASSERT_TRUE(rc.cast({5, 5, 1.0f}, {-1, 0, 0}, 50, hit));
    EXPECT_EQ(s.objects[std::size_t(hit.object)].id, "block");
    EXPECT_NEAR(hit.t, 2.75f, 0.01f);  // triangle's right edge at x = 2.25 for y = 5
}

TEST(RayCaster, hits_octomap_voxels) {
    const Scene s = loadSceneByName("corridor");
    RayCaster rc(s);
    RayCaster::Hit hit;
    // Looking along the corridor walls from the start, every horizontal ray hits something.
    int hits = 0;
    for (int i = 0; i < 36; ++i) {
        const float a = float(i) * 0.1745f;
        if (rc.cast({float(s.start.x), float(s.start.y), 1.0f}, {std::cos(a), std::sin(a), 0}, 60, hit)) ++hits;
    }
    EXPECT_GE(hits, 30);
    EXPECT_GT(rc.primitiveCount(), s.voxels.size() - 1);
}

TEST(LidarModel, a_sweep_in_a_room_has_the_helios_pattern_and_true_ranges) {
    const Scene s = parseScene(test::roomScene(), "t.json");
    RayCaster rc(s);
    LidarModel lidar(LidarConfig{}, 1);
    EXPECT_EQ(lidar.raysPerSweep(), 57600u);
    sitewalk::core::Pose3 T = sitewalk::core::Pose3::Identity();
    T.translation() = Eigen::Vector3d(5, 5, 0.5);
    const auto cloud = lidar.scan(rc, sitewalk::core::Timestamp::fromSeconds(2), [&](double) { return T; });
    ASSERT_TRUE(cloud.hasTimes());
    // Upward beams above the 3 m walls escape near the corners only; nearly all rays return.
    EXPECT_GT(cloud.size(), 50000u);
    EXPECT_LE(cloud.size(), 57600u);
    float max_t = 0;
    int checked = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        max_t = std::max(max_t, cloud.time_offset[i]);
        const Eigen::Vector3f p = cloud.points[i];
        const Eigen::Vector3d w = T * p.cast<double>();
        // Every point lies on the floor or on a wall face (within the noise).
        const double d_floor = std::abs(w.z());
        const double d_wall = std::min({std::abs(w.x() - 0.1), std::abs(w.x() - 9.9), std::abs(w.y() - 0.1), std::abs(w.y() - 9.9)});
        EXPECT_LT(std::min(d_floor, d_wall), 0.06) << "point " << i << " at " << w.transpose();
        if (std::min(d_floor, d_wall) >= 0.06 && ++checked > 5) break;
    }
    EXPECT_GT(max_t, 0.09f);
    EXPECT_LT(max_t, 0.1f);
    // The lowest ring (-55 deg) hits the floor at 0.5 / tan(55 deg) horizontally.
    for (std::size_t i = 0; i < cloud.size(); ++i)
        if (cloud.ring[i] == 0) {
            EXPECT_NEAR(cloud.points[i].head<2>().norm(), 0.5 / std::tan(55.0 * M_PI / 180), 0.03);
            break;
        }
}

TEST(LidarModel, motion_during_a_sweep_distorts_it) {
    const Scene s = parseScene(test::roomScene(), "t.json");
    RayCaster rc(s);
    LidarModel lidar(LidarConfig{}, 1);
    auto at = [](double x) {
        sitewalk::core::Pose3 T = sitewalk::core::Pose3::Identity();
        T.translation() = Eigen::Vector3d(x, 5, 0.5);
        return T;
    };
    // Walking 1 m during the sweep; reading every point with the start pose misplaces them.
    const auto b = lidar.scan(rc, {}, [&](double t) { return at(5 + 10 * t); });
    int off = 0, on_when_deskewed = 0;
    for (std::size_t i = 0; i < b.size(); ++i) {
        auto surfaceDistance = [](const Eigen::Vector3d& w) {
            return std::min({std::abs(w.z()), std::abs(w.x() - 0.1), std::abs(w.x() - 9.9), std::abs(w.y() - 0.1),
                             std::abs(w.y() - 9.9)});
        };
        if (surfaceDistance(at(5) * b.points[i].cast<double>()) > 0.2) ++off;
        if (surfaceDistance(at(5 + 10 * b.time_offset[i]) * b.points[i].cast<double>()) < 0.06) ++on_when_deskewed;
    }
    EXPECT_GT(off, 5000);
    EXPECT_GT(on_when_deskewed, int(b.size()) - 50);
}
