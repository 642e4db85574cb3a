// Placing a hazard seen in a frame on the map: through the OctoMap, onto the floor, or
// only a bearing when the ray meets nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <octomap/OcTree.h>

#include "core/slam/hazard_placement.hpp"

using namespace sitewalk::core;
using slam::MapPlacement;

namespace {

// A wall across the room at x = 5 m, 0.1 m voxels, from y -3..3 and z 0..2.
octomap::OcTree wallAtFive() {
    octomap::OcTree tree(0.1);
    for (double y = -3; y <= 3; y += 0.05)
        for (double z = 0.05; z <= 2; z += 0.05) tree.updateNode(octomap::point3d(5.02f, float(y), float(z)), true);
    return tree;
}

// The camera 0.4 m above the floor at the base, level.
CameraModel level() {
    Pose3 mount = Pose3::Identity();
    mount.translation() = Eigen::Vector3d(0.3, 0, 0.4);
    return goTwoFrontCamera(mount);
}

}  // namespace

TEST(HazardPlacement, a_box_in_the_middle_lands_on_the_wall_it_shows) {
    const octomap::OcTree tree = wallAtFive();
    Pose3 base = Pose3::Identity();
    base.translation() = Eigen::Vector3d(1.0, 0.5, 0.0);
    const ImageBox box{0.45, 0.4, 0.55, 0.6};
    const MapPlacement p = slam::placeOnMap(level(), base, box, slam::PlaceBy::Centre, &tree, 0.0);
    EXPECT_EQ(p.place.kind, PlacementKind::Map);
    EXPECT_NEAR(p.place.position.x(), 5.0, 0.1);
    EXPECT_NEAR(p.place.position.y(), 0.5, 0.05);
    EXPECT_NEAR(p.place.position.z(), 0.4, 0.05);
    EXPECT_NEAR(p.range_m, 3.7, 0.1);
    // The box is a fifth of the image tall (its larger extent): at 3.7 m the hazard is within
    // half of that angle, plus a voxel.
    const double half = 0.5 * 0.2 * level().vfovDeg() * M_PI / 180;
    EXPECT_NEAR(p.place.uncertainty_m, p.range_m * std::tan(half) + 0.1, 1e-9);
    EXPECT_NEAR(p.place.uncertainty_m, 0.54, 0.03);
}

TEST(HazardPlacement, the_robot_turned_places_the_hazard_where_it_looked) {
    const octomap::OcTree tree = wallAtFive();
    Pose3 base = Pose3::Identity();
    base.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();  // facing a little left
    const MapPlacement p = slam::placeOnMap(level(), base, {0.45, 0.45, 0.55, 0.55}, slam::PlaceBy::Centre, &tree, 0.0);
    ASSERT_EQ(p.place.kind, PlacementKind::Map);
    EXPECT_NEAR(p.place.position.x(), 5.0, 0.1);
    EXPECT_NEAR(std::atan2(p.place.position.y() - 0.3 * std::sin(0.3), p.place.position.x() - 0.3 * std::cos(0.3)), 0.3, 0.02);
}

TEST(HazardPlacement, a_floor_hazard_uses_the_bottom_edge_and_ends_on_the_floor) {
    const octomap::OcTree tree = wallAtFive();
    // Bottom edge at 0.8 of the image: below the horizon, so the ray meets the floor first.
    const ImageBox puddle{0.4, 0.6, 0.6, 0.8};
    const CameraModel cam = level();
    const MapPlacement p = slam::placeOnMap(cam, Pose3::Identity(), puddle, slam::PlaceBy::BottomEdge, &tree, 0.0);
    ASSERT_EQ(p.place.kind, PlacementKind::Floor);
    EXPECT_NEAR(p.place.position.z(), 0.0, 1e-9);
    const double down = std::atan((0.8 - 0.5) * cam.height / cam.focal());
    EXPECT_NEAR(p.place.position.x(), 0.3 + 0.4 / std::tan(down), 1e-6);
    // Without a map the floor still places it.
    const MapPlacement q = slam::placeOnMap(cam, Pose3::Identity(), puddle, slam::PlaceBy::BottomEdge, nullptr, 0.0);
    EXPECT_EQ(q.place.kind, PlacementKind::Floor);
    EXPECT_NEAR(q.place.position.x(), p.place.position.x(), 1e-9);
}

TEST(HazardPlacement, a_ray_into_nothing_keeps_only_its_bearing) {
    const octomap::OcTree tree = wallAtFive();
    Pose3 base = Pose3::Identity();
    base.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();  // facing away from the wall
    const MapPlacement p = slam::placeOnMap(level(), base, {0.4, 0.1, 0.6, 0.3}, slam::PlaceBy::Centre, &tree, 0.0);  // above the horizon
    EXPECT_EQ(p.place.kind, PlacementKind::Bearing);
    EXPECT_EQ(p.range_m, 0.0);
    EXPECT_NEAR(p.place.bearing.x(), -std::cos(std::atan(0.3 * 720 / level().focal())), 0.01);
    EXPECT_GT(p.place.bearing.z(), 0);
    EXPECT_STREQ(toString(p.place.kind), "bearing");
}

// A flat thing on the floor (a puddle 2 to 4 m ahead): its box's centre ray lands short, at
// the harmonic mean of the two distances; its footprint's middle is at 3 m, where it is.
TEST(HazardPlacement, a_flat_hazard_is_placed_at_the_middle_of_its_footprint) {
    const CameraModel cam = level();
    auto rowOf = [&](double x) { return 0.5 + 0.4 / (x - 0.3) * cam.focal() / cam.height; };  // floor point x ahead
    const ImageBox puddle{0.45, rowOf(4.0), 0.55, rowOf(2.0)};
    const MapPlacement by_foot = slam::placeOnMap(cam, Pose3::Identity(), puddle, slam::PlaceBy::Footprint, nullptr, 0.0);
    ASSERT_EQ(by_foot.place.kind, PlacementKind::Floor);
    EXPECT_NEAR(by_foot.place.position.x(), 3.0, 1e-6);
    EXPECT_NEAR(by_foot.place.position.z(), 0.0, 1e-9);
    EXPECT_NEAR(by_foot.place.uncertainty_m, 1.0 + 0.05, 1e-6);  // half its 2 m depth, plus a voxel
    const MapPlacement by_centre = slam::placeOnMap(cam, Pose3::Identity(), puddle, slam::PlaceBy::Centre, nullptr, 0.0);
    EXPECT_LT(by_centre.place.position.x(), 2.9);
    // A thing reaching above the horizon has no far edge on the floor: its centre ray.
    const ImageBox tall{0.45, 0.3, 0.55, rowOf(2.0)};
    const MapPlacement t = slam::placeOnMap(cam, Pose3::Identity(), tall, slam::PlaceBy::Footprint, nullptr, 0.0);
    const MapPlacement c = slam::placeOnMap(cam, Pose3::Identity(), tall, slam::PlaceBy::Centre, nullptr, 0.0);
    EXPECT_EQ(t.place.kind, c.place.kind);
    EXPECT_NEAR(t.place.position.x(), c.place.position.x(), 1e-9);
}

// The LiDAR map holds the floor too: a ray to a puddle enters the floor's voxels short of the
// puddle; the floor plane places it where it is.
TEST(HazardPlacement, a_ray_into_the_floors_own_voxels_ends_on_the_floor_plane) {
    octomap::OcTree tree(0.1);
    for (double x = 0.5; x <= 8; x += 0.05)
        for (double y = -2; y <= 2; y += 0.05) tree.updateNode(octomap::point3d(float(x), float(y), -0.02f), true);
    const CameraModel cam = level();
    const ImageBox puddle{0.45, 0.6, 0.55, 0.7};
    const MapPlacement with_map = slam::placeOnMap(cam, Pose3::Identity(), puddle, slam::PlaceBy::Centre, &tree, 0.0);
    const MapPlacement floor_only = slam::placeOnMap(cam, Pose3::Identity(), puddle, slam::PlaceBy::Centre, nullptr, 0.0);
    EXPECT_EQ(with_map.place.kind, PlacementKind::Floor);
    EXPECT_NEAR(with_map.place.position.x(), floor_only.place.position.x(), 1e-9);
}

// A box that touches the image's border shows part of the hazard: the same view, cut by the
// left edge, is placed where its centre ray goes but counts as kCutBoxFactor times less
// certain, so a view that shows the whole hazard outweighs it.
TEST(HazardPlacement, a_box_cut_by_the_images_border_is_less_certain) {
    const octomap::OcTree tree = wallAtFive();
    Pose3 base = Pose3::Identity();
    base.translation() = Eigen::Vector3d(3.0, 0.0, 0.0);  // near enough that the left edge's ray meets the wall
    const MapPlacement whole = slam::placeOnMap(level(), base, {0.05, 0.4, 0.15, 0.6}, slam::PlaceBy::Centre, &tree, 0.0);
    const MapPlacement cut = slam::placeOnMap(level(), base, {0.0, 0.4, 0.10, 0.6}, slam::PlaceBy::Centre, &tree, 0.0);
    ASSERT_EQ(whole.place.kind, PlacementKind::Map);
    ASSERT_EQ(cut.place.kind, PlacementKind::Map);
    EXPECT_FALSE(slam::boxIsCut({0.05, 0.4, 0.15, 0.6}));
    for (const ImageBox b : {ImageBox{0.0, 0.4, 0.1, 0.6}, ImageBox{0.4, 0.0, 0.5, 0.2}, ImageBox{0.9, 0.4, 1.0, 0.6},
                             ImageBox{0.4, 0.8, 0.5, 0.995}})
        EXPECT_TRUE(slam::boxIsCut(b)) << b.x0 << " " << b.y0 << " " << b.x1 << " " << b.y1;
    // The same angular size at about the same range: only the factor tells them apart.
    EXPECT_NEAR(cut.place.uncertainty_m / whole.place.uncertainty_m, slam::kCutBoxFactor, 0.15 * slam::kCutBoxFactor);
    EXPECT_GT(cut.place.uncertainty_m, 2.5 * whole.place.uncertainty_m);
}

// Who is placed by which ray: a person by their feet, a thing that is itself the hazard or a
// raised load by its centre, what lies on the floor by its footprint.
TEST(HazardPlacement, each_category_has_its_ray) {
    EXPECT_EQ(slam::placeByFor(HazardCategory::Ppe), slam::PlaceBy::BottomEdge);
    EXPECT_EQ(slam::placeByFor(HazardCategory::Falls), slam::PlaceBy::Centre);
    EXPECT_EQ(slam::placeByFor(HazardCategory::StruckBy), slam::PlaceBy::Centre);
    EXPECT_EQ(slam::placeByFor(HazardCategory::Housekeeping), slam::PlaceBy::Footprint);
    EXPECT_EQ(slam::placeByFor(HazardCategory::Electrical), slam::PlaceBy::Footprint);
}
