#include "core/slam/hazard_placement.hpp"

#include <algorithm>
#include <cmath>
#include <octomap/OcTree.h>

namespace sitewalk::core::slam {

bool placedByBottomEdge(HazardCategory category) {
    return category == HazardCategory::Falls || category == HazardCategory::Ppe;
}

MapPlacement placeOnMap(const CameraModel& camera, const Pose3& map_T_base, const ImageBox& box, bool on_floor,
                        const octomap::OcTree* map, double floor_z, double max_range_m) {
    const Pose3 map_T_camera = map_T_base * camera.base_T_camera;
    const Eigen::Vector2d at = on_floor ? box.bottomCentre() : box.centre();
    MapPlacement out;
    HazardPlace& place = out.place;
    place.position = map_T_camera.translation();
    place.bearing = (map_T_camera.linear() * camera.ray(at)).normalized();
    const Eigen::Vector3d o = place.position;
    const Eigen::Vector3d d = place.bearing;

    double range = -1;
    double voxel = 0.05;
    if (map) {
        voxel = map->getResolution();
        octomap::point3d end;
        const bool hit = map->castRay(octomap::point3d(float(o.x()), float(o.y()), float(o.z())),
                                      octomap::point3d(float(d.x()), float(d.y()), float(d.z())), end,
                                      /*ignoreUnknownCells=*/true, max_range_m);
        if (hit) {
            // The voxel's centre, brought back onto the ray: where the ray enters the obstacle.
            const Eigen::Vector3d c(end.x(), end.y(), end.z());
            range = std::max(0.0, (c - o).dot(d) - voxel / 2);
            place.kind = PlacementKind::Map;
        }
    }
    if (d.z() < -1e-6) {
        const double t_floor = (floor_z - o.z()) / d.z();
        if (t_floor > 0 && t_floor <= max_range_m && (range < 0 || t_floor < range)) {
            range = t_floor;
            place.kind = PlacementKind::Floor;
        }
    }
    if (range < 0) {
        place.kind = PlacementKind::Bearing;
        return out;
    }
    out.range_m = range;
    place.position = o + range * d;
    // Half the box's larger angular extent at that range: the hazard is somewhere in the box.
    const double half_angle_h = 0.5 * box.width() * camera.hfov_deg * M_PI / 180.0;
    const double half_angle_v = 0.5 * box.height() * camera.vfovDeg() * M_PI / 180.0;
    place.uncertainty_m = range * std::tan(std::min(std::max(half_angle_h, half_angle_v), 1.2)) + voxel;
    return out;
}

}  // namespace sitewalk::core::slam
