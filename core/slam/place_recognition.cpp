#include "core/slam/place_recognition.hpp"

#include <cmath>

namespace sitewalk::core::slam {

static Points thinned(const Points& points, int max_points) {
    if (static_cast<int>(points.size()) <= max_points) return points;
    Points out;
    const double step = static_cast<double>(points.size()) / max_points;
    for (int i = 0; i < max_points; ++i) out.push_back(points[static_cast<std::size_t>(i * step)]);
    return out;
}

static PlaceMatch judge(const IcpResult& r, const PlaceConfig& config) {
    PlaceMatch m;
    m.pose = r.pose;
    m.fitness = r.fitness;
    m.rmse = r.rmse;
    m.accepted = r.fitness >= config.min_fitness && r.rmse <= config.max_rmse;
    return m;
}

PlaceMatch verifyPlace(const Points& source, const VoxelHashMap& map, const Pose3& guess, const PlaceConfig& config) {
    IcpConfig icp;
    icp.max_iterations = 20;
    Pose3 T = guess;
    IcpResult r;
    const Points coarse = config.coarse_voxel > 0 ? voxelDownsample(source, config.coarse_voxel) : source;
    const Points middle = config.coarse_voxel > 0 ? voxelDownsample(source, 0.6 * config.coarse_voxel) : source;
    for (const double d : {1.0, 0.5, 0.25, 0.15}) {
        // Fine stages: the 2x2x2 voxels nearest each point hold its match within d
        r = alignToMap(d > 0.3 ? coarse : d > 0.2 ? middle : source, map, T, d, d / 3.0, d > 0.3, icp);
        T = r.pose;
    }
    return judge(r, config);
}

PlaceMatch relocalize(const Points& source, const VoxelHashMap& map, const std::vector<Pose3>& places,
                      const PlaceConfig& config) {
    const Points coarse = thinned(source, config.max_source_points);
    IcpConfig icp;
    icp.max_iterations = 10;
    PlaceMatch best;
    Pose3 best_pose = Pose3::Identity();
    for (const Pose3& place : places) {
        const double yaw0 = std::atan2(place.rotation()(1, 0), place.rotation()(0, 0));
        for (int k = 0; k < config.yaw_steps; ++k) {
            Pose3 guess = Pose3::Identity();
            guess.linear() = Eigen::AngleAxisd(yaw0 + 2 * M_PI * k / config.yaw_steps, Eigen::Vector3d::UnitZ())
                                 .toRotationMatrix();
            guess.translation() = place.translation();
            IcpResult r = alignToMap(coarse, map, guess, 1.5, 0.5, true, icp);
            r = alignToMap(coarse, map, r.pose, 0.5, 0.17, true, icp);
            if (r.fitness > best.fitness) {
                best.fitness = r.fitness;
                best_pose = r.pose;
            }
        }
    }
    if (best.fitness <= 0) return best;
    return verifyPlace(source, map, best_pose, config);
}

}  // namespace sitewalk::core::slam
