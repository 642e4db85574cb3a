#include "core/slam/octomap_builder.hpp"

namespace sitewalk::core::slam {

void insertIntoOctoMap(octomap::OcTree& tree, const std::vector<const Points*>& clouds,
                       const std::vector<Pose3>& sensor_poses, const OctoMapConfig& config) {
    const double r2 = config.max_range * config.max_range;
    for (std::size_t k = 0; k < clouds.size() && k < sensor_poses.size(); ++k) {
        octomap::Pointcloud scan;
        scan.reserve(clouds[k]->size());
        for (const Eigen::Vector3d& ps : voxelDownsample(*clouds[k], config.resolution)) {
            if (ps.squaredNorm() > r2) continue;
            const Eigen::Vector3d p = sensor_poses[k] * ps;
            scan.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
        }
        const Eigen::Vector3d o = sensor_poses[k].translation();
        tree.insertPointCloud(scan, octomap::point3d(static_cast<float>(o.x()), static_cast<float>(o.y()),
                                                     static_cast<float>(o.z())),
                              config.max_range, true, true);
    }
    tree.updateInnerOccupancy();
}

std::unique_ptr<octomap::OcTree> buildOctoMap(const std::vector<const Points*>& clouds,
                                              const std::vector<Pose3>& sensor_poses, const OctoMapConfig& config) {
    auto tree = std::make_unique<octomap::OcTree>(config.resolution);
    insertIntoOctoMap(*tree, clouds, sensor_poses, config);
    return tree;
}

}  // namespace sitewalk::core::slam
