#pragma once
// The local map ICP registers against: a few points per voxel in a hash table, kept
// bounded by dropping voxels far from the sensor. Each voxel also keeps the running mean
// and scatter of the points fed to it, so a planar voxel answers a query with its plane in
// one lookup (point-to-plane, noise averaged over many sweeps). Not thread-safe; one owner.
#include <Eigen/Core>
#include <tsl/robin_map.h>
#include <vector>

#include "core/slam/preprocessing.hpp"
#include "core/slam/voxel.hpp"

namespace sitewalk::core::slam {

struct VoxelMapConfig {
    double voxel_size = 0.2;       // m
    int max_points_per_voxel = 20;
    double max_distance = 30.0;    // m from the sensor; farther voxels are dropped
    std::size_t max_points = 0;    // point budget (0: none); over it, the voxels farthest from the sensor go
    int max_plane_samples = 200;   // points a voxel's plane statistics average at most
    double max_plane_thickness = 0.03;  // m: thicker voxels are not planes (corners, clutter)
    // m: a plane's points must also spread this much (standard deviation) across its second
    // direction. One scan line widened by range noise is thin in the third direction too; on
    // a wall it would pass as a floor plane at the ring's height and pin z, roll and pitch to
    // the sweeps that built the map.
    double min_plane_spread = 0.0;  // 0: off here; LidarOdometry sets 0.03 (OdometryConfig)
};

class VoxelHashMap {
public:
    explicit VoxelHashMap(const VoxelMapConfig& config = {});

    void clear() {
        voxels_.clear();
        points_ = 0;
    }
    bool empty() const { return voxels_.empty(); }
    std::size_t voxelCount() const { return voxels_.size(); }
    std::size_t pointCount() const { return points_; }
    const VoxelMapConfig& config() const { return config_; }

    // Points in the map frame; a voxel takes a point while it has room and the point is not
    // too close to one it already holds. Every point feeds the voxel's plane statistics.
    void addPoints(const Points& points);
    // Drops voxels farther than max_distance from `origin`, then, over the point budget, the
    // farthest ones until the map holds 90 % of it (so trimming is not needed every sweep).
    void removeFarFrom(const Eigen::Vector3d& origin);

    struct Neighbor {
        Eigen::Vector3d point;
        Eigen::Vector3d normal;  // of the voxel's points, when they are planar
        bool planar = false;
        bool level = false;  // the voxel's points are thin in z (a floor, or one scan line across one)
        double dist2 = 0;
    };
    // Nearest map point to `q`. The narrow search looks at the 2x2x2 voxels nearest q (exact
    // within half a voxel); the wide one at all 27 around it.
    bool nearest(const Eigen::Vector3d& q, bool wide, Neighbor& out) const;

    // Fast correspondence for ICP: the voxel holding `q` (else the nearest occupied one of
    // the 2x2x2 block around it). Planar voxel: `point` is the plane's mean, `dist2` the
    // squared point-to-plane distance. Otherwise the nearest stored point of that voxel.
    bool match(const Eigen::Vector3d& q, Neighbor& out) const;

    Points points() const;

private:
    struct Bucket {
        std::vector<Eigen::Vector3d> points;
        Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // statistics are relative to it
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
        int samples = 0, fitted = 0;
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
        bool planar = false;
        bool level = false;
        bool dirty = false;  // addPoints refits it at its end
    };
    void scanBucket(const Voxel& v, const Eigen::Vector3d& q, const Bucket*& best_bucket, const Eigen::Vector3d*& best,
                    double& best2) const;
    void fitPlane(Bucket& b) const;
    bool planeOf(const Eigen::Vector3d& sum, const Eigen::Matrix3d& scatter, double n, Eigen::Vector3d& normal) const;
    static void answer(const Bucket& b, const Eigen::Vector3d& q, Neighbor& out);

    VoxelMapConfig config_;
    double inv_size_;
    double min_spacing2_;
    tsl::robin_map<Voxel, Bucket, VoxelHash> voxels_;
    std::size_t points_ = 0;  // stored points over all voxels
};

}  // namespace sitewalk::core::slam
