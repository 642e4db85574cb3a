#include "core/slam/hazard_placement.hpp"

#include <algorithm>
#include <cmath>
#include <octomap/OcTree.h>

namespace sitewalk::core::slam {

PlaceBy placeByFor(HazardCategory category) {
    switch (category) {
        case HazardCategory::Ppe: return PlaceBy::BottomEdge;  // a person's feet
        case HazardCategory::Falls:
        case HazardCategory::StruckBy: return PlaceBy::Centre;
        case HazardCategory::Housekeeping:
        case HazardCategory::Electrical:
        case HazardCategory::Other: return PlaceBy::Footprint;
    }
    return PlaceBy::Centre;
}

bool boxIsCut(const ImageBox& box) {
    constexpr double kEdge = 0.01;
    return box.x0 <= kEdge || box.y0 <= kEdge || box.x1 >= 1 - kEdge || box.y1 >= 1 - kEdge;
}

namespace {

// Where one ray from the camera through a normalised image point ends: range < 0 when it
// meets neither the map nor the floor within range.
struct RayEnd {
    PlacementKind kind = PlacementKind::Bearing;
    Eigen::Vector3d bearing;
    double range = -1;
};

RayEnd cast(const CameraModel& camera, const Pose3& map_T_camera, const Eigen::Vector2d& at,
            const octomap::OcTree* map, double floor_z, double max_range_m) {
    RayEnd out;
    const Eigen::Vector3d o = map_T_camera.translation();
    out.bearing = (map_T_camera.linear() * camera.ray(at)).normalized();
    const Eigen::Vector3d& d = out.bearing;
    if (map) {
        const double voxel = map->getResolution();
        octomap::point3d end;
        const bool hit = map->castRay(octomap::point3d(float(o.x()), float(o.y()), float(o.z())),
                                      octomap::point3d(float(d.x()), float(d.y()), float(d.z())), end,
                                      /*ignoreUnknownCells=*/true, max_range_m);
        if (hit) {
            // The voxel's centre, brought back onto the ray: where the ray enters the obstacle.
            const Eigen::Vector3d c(end.x(), end.y(), end.z());
            out.range = std::max(0.0, (c - o).dot(d) - voxel / 2);
            out.kind = PlacementKind::Map;
        }
    }
    if (d.z() < -1e-6) {
        const double t_floor = (floor_z - o.z()) / d.z();
        // A map hit within a voxel and a half of the floor is the floor's own voxels: at the
        // camera's grazing angle the ray enters their top a few decimetres short of where it
        // meets the floor, so the floor plane places it better.
        const double voxel = map ? map->getResolution() : 0.0;
        const bool hit_is_floor = out.range >= 0 && (o + out.range * d).z() <= floor_z + 1.5 * voxel;
        if (t_floor > 0 && t_floor <= max_range_m && (out.range < 0 || t_floor < out.range || hit_is_floor)) {
            out.range = t_floor;
            out.kind = PlacementKind::Floor;
        }
    }
    if (out.range < 0) out.kind = PlacementKind::Bearing;
    return out;
}

}  // namespace

MapPlacement placeOnMap(const CameraModel& camera, const Pose3& map_T_base, const ImageBox& box, PlaceBy by,
                        const octomap::OcTree* map, double floor_z, double max_range_m) {
    const Pose3 map_T_camera = map_T_base * camera.base_T_camera;
    const Eigen::Vector3d o = map_T_camera.translation();
    const double voxel = map ? map->getResolution() : 0.05;
    MapPlacement out;
    HazardPlace& place = out.place;
    place.position = o;

    if (by == PlaceBy::Footprint) {
        const RayEnd near = cast(camera, map_T_camera, box.bottomCentre(), map, floor_z, max_range_m);
        const RayEnd far = cast(camera, map_T_camera, {box.centre().x(), box.y0}, map, floor_z, max_range_m);
        if (near.range >= 0 && far.range >= 0) {
            const Eigen::Vector3d a = o + near.range * near.bearing, b = o + far.range * far.bearing;
            place.position = (a + b) / 2;
            place.kind = near.kind == PlacementKind::Map || far.kind == PlacementKind::Map ? PlacementKind::Map
                                                                                            : PlacementKind::Floor;
            out.range_m = (place.position - o).norm();
            place.bearing = (place.position - o).normalized();
            // Half its depth on the floor or half its width at that range, whichever is larger.
            const double half_width = out.range_m * std::tan(0.5 * box.width() * camera.hfov_deg * M_PI / 180.0);
            place.uncertainty_m = std::max(0.5 * (b - a).norm(), half_width) + voxel;
            if (boxIsCut(box)) place.uncertainty_m *= kCutBoxFactor;
            return out;
        }
        // The top edge meets nothing (the thing reaches above the horizon): its centre ray.
    }
    const Eigen::Vector2d middle = by == PlaceBy::BottomEdge ? box.bottomCentre() : box.centre();
    const RayEnd main = cast(camera, map_T_camera, middle, map, floor_z, max_range_m);
    place.bearing = main.bearing;
    if (main.range < 0) {
        place.kind = PlacementKind::Bearing;
        return out;
    }
    place.kind = main.kind;
    out.range_m = main.range;
    place.position = o + main.range * main.bearing;
    // Half the box's larger angular extent at that range: the hazard is somewhere in the box.
    const double half_angle_h = 0.5 * box.width() * camera.hfov_deg * M_PI / 180.0;
    const double half_angle_v = 0.5 * box.height() * camera.vfovDeg() * M_PI / 180.0;
    place.uncertainty_m = main.range * std::tan(std::min(std::max(half_angle_h, half_angle_v), 1.2)) + voxel;
    if (boxIsCut(box)) place.uncertainty_m *= kCutBoxFactor;
    return out;
}

}  // namespace sitewalk::core::slam
