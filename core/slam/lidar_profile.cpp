#include "core/slam/lidar_profile.hpp"

namespace sitewalk::core::slam {

std::optional<LidarProfile> lidarProfileFromName(std::string_view name) {
    if (name == "32beam") return LidarProfile::Spinning;
    if (name == "l1") return LidarProfile::UnitreeL1;
    return std::nullopt;
}

SlamConfig slamConfigFor(LidarProfile profile, const Pose3& lidar_extrinsic) {
    SlamConfig c;
    c.lidar_extrinsic = lidar_extrinsic;
    if (profile == LidarProfile::UnitreeL1) {
        // A cloud holds 2,160 points, most on the floor within 3 m: finer voxels keep enough of
        // them, and the sensor sits 0.27 m above the floor (under the head), not 0.52 m.
        // See docs/BENCHMARKS.md, "The Go2's Unitree L1".
        OdometryConfig& o = c.odometry;
        o.voxel_size = 0.1;
        o.source_voxel_factor = 1.0;
        o.min_points = 50;
        o.min_structure_points = 60;
        o.sweep_icp.floor_below = 0.2;
        o.warmup_sweeps = 9;  // the first second's clouds make the first map
        // Its floor voxels hold a few scattered points for many clouds: matched to their level,
        // not to their points, which held the estimate back where the map saw them (scene A,
        // 40 s, LiDAR alone: ATE 2.96 -> 0.24 m). And it sees walls in a thin band: where the
        // matches tell x, y or yaw less than 100 full-weight matches would, the pose keeps the
        // motion guess (0.24 -> 0.05 m). See docs/BENCHMARKS.md, "The Go2's Unitree L1".
        o.sweep_icp.sparse_floor_planes = true;
        o.sweep_icp.degenerate_information = 100;
    }
    return c;
}

}  // namespace sitewalk::core::slam
