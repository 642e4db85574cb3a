#include "core/slam/voxel_hash_map.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace sitewalk::core::slam {

VoxelHashMap::VoxelHashMap(const VoxelMapConfig& config)
    : config_(config),
      inv_size_(1.0 / config.voxel_size),
      min_spacing2_(config.voxel_size * config.voxel_size / std::max(1, config.max_points_per_voxel)) {}

bool VoxelHashMap::planeOf(const Eigen::Vector3d& sum, const Eigen::Matrix3d& scatter, double n,
                           Eigen::Vector3d& normal) const {
    const Eigen::Vector3d m = sum / n;
    const Eigen::Matrix3d C = scatter / n - m * m.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(C);
    const Eigen::Vector3d ev = es.eigenvalues();  // ascending
    // Planar: thin in one direction, spread in the two others
    const double thick2 = config_.max_plane_thickness * config_.max_plane_thickness;
    if (ev(1) <= 0 || ev(0) > 0.2 * ev(1) || ev(0) > thick2) return false;
    if (ev(1) < config_.min_plane_spread * config_.min_plane_spread) return false;  // a line, not a plane
    normal = es.eigenvectors().col(0).normalized();
    return normal.allFinite();
}

void VoxelHashMap::fitPlane(Bucket& b) const {
    b.fitted = b.samples;
    b.planar = false;
    const double n = b.samples;
    b.mean = b.origin + b.sum / n;
    const double mz = b.sum.z() / n;
    b.level = b.samples >= 3 &&
              b.scatter(2, 2) / n - mz * mz < config_.max_plane_thickness * config_.max_plane_thickness;
    b.planar = b.samples >= 6 && planeOf(b.sum, b.scatter, n, b.normal);
}

void VoxelHashMap::addPoints(const Points& points) {
    const auto cap = static_cast<std::size_t>(std::max(1, config_.max_points_per_voxel));
    // Voxels whose statistics changed, each once (a flag in the bucket: a hash set of them
    // cost as much as the insertion itself)
    std::vector<Voxel> changed;
    auto refit = [&](const Voxel& v, Bucket& b) {
        if (b.dirty) return;
        b.dirty = true;
        changed.push_back(v);
    };
    for (const auto& p : points) {
        const Voxel v = toVoxel(p, inv_size_);
        auto it = voxels_.find(v);
        if (it == voxels_.end()) {
            Bucket b;
            b.points.reserve(cap);
            b.points.push_back(p);
            b.origin = p;
            b.samples = 1;
            b.dirty = true;
            voxels_.emplace(v, std::move(b));
            ++points_;
            changed.push_back(v);
            continue;
        }
        Bucket& b = it.value();
        if (b.samples < config_.max_plane_samples) {
            const Eigen::Vector3d d = p - b.origin;
            b.sum += d;
            b.scatter.noalias() += d * d.transpose();
            ++b.samples;
            // Refit while young, then each time the statistics grew by a quarter
            if (b.samples < 12 || b.samples >= b.fitted + std::max(4, b.fitted / 4) ||
                b.samples == config_.max_plane_samples)
                refit(v, b);
        }
        if (b.points.size() >= cap) continue;
        bool crowded = false;
        for (const auto& q : b.points)
            if ((q - p).squaredNorm() < min_spacing2_) {
                crowded = true;
                break;
            }
        if (!crowded) {
            b.points.push_back(p);
            ++points_;
        }
    }
    for (const Voxel& v : changed) {
        Bucket& b = voxels_.find(v).value();
        b.dirty = false;
        fitPlane(b);
    }
}

void VoxelHashMap::removeFarFrom(const Eigen::Vector3d& origin) {
    const double max2 = config_.max_distance * config_.max_distance;
    for (auto it = voxels_.begin(); it != voxels_.end();) {
        if ((it->second.points.front() - origin).squaredNorm() > max2) {
            points_ -= it->second.points.size();
            it = voxels_.erase(it);
        } else {
            ++it;
        }
    }
    if (config_.max_points == 0 || points_ <= config_.max_points) return;
    // Over budget: keep the nearest voxels holding 90 % of it
    std::vector<std::pair<double, Voxel>> by_distance;
    by_distance.reserve(voxels_.size());
    for (const auto& [v, b] : voxels_) by_distance.emplace_back((b.points.front() - origin).squaredNorm(), v);
    std::sort(by_distance.begin(), by_distance.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    const std::size_t keep = config_.max_points * 9 / 10;
    std::size_t kept = 0, i = 0;
    for (; i < by_distance.size(); ++i) {
        const std::size_t n = voxels_.find(by_distance[i].second)->second.points.size();
        if (kept + n > keep) break;
        kept += n;
    }
    for (; i < by_distance.size(); ++i) voxels_.erase(by_distance[i].second);
    points_ = kept;
}

void VoxelHashMap::scanBucket(const Voxel& v, const Eigen::Vector3d& q, const Bucket*& best_bucket,
                              const Eigen::Vector3d*& best, double& best2) const {
    const auto it = voxels_.find(v);
    if (it == voxels_.end()) return;
    for (const auto& p : it->second.points) {
        const double d2 = (p - q).squaredNorm();
        if (d2 < best2) {
            best2 = d2;
            best = &p;
            best_bucket = &it->second;
        }
    }
}

bool VoxelHashMap::nearest(const Eigen::Vector3d& q, bool wide, Neighbor& out) const {
    const Eigen::Vector3d s = q * inv_size_;
    const Voxel c(static_cast<int>(std::floor(s.x())), static_cast<int>(std::floor(s.y())),
                  static_cast<int>(std::floor(s.z())));
    const Eigen::Vector3d* best = nullptr;
    const Bucket* bucket = nullptr;
    double best2 = std::numeric_limits<double>::max();
    if (wide) {
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dz = -1; dz <= 1; ++dz) scanBucket(c + Voxel(dx, dy, dz), q, bucket, best, best2);
    } else {
        // The neighbour on the side of the voxel the query sits closer to, per axis.
        const Voxel side((s.x() - c.x() < 0.5) ? -1 : 1, (s.y() - c.y() < 0.5) ? -1 : 1,
                         (s.z() - c.z() < 0.5) ? -1 : 1);
        for (int m = 0; m < 8; ++m)
            scanBucket(c + Voxel((m & 1) ? side.x() : 0, (m & 2) ? side.y() : 0, (m & 4) ? side.z() : 0), q,
                       bucket, best, best2);
    }
    if (!best) return false;
    out.point = *best;
    out.normal = bucket->normal;
    out.planar = bucket->planar;
    out.level = bucket->level;
    out.dist2 = best2;
    return true;
}

void VoxelHashMap::answer(const Bucket& b, const Eigen::Vector3d& q, Neighbor& out) {
    out.normal = b.normal;
    out.planar = b.planar;
    out.level = b.level;
    if (b.planar) {
        const double e = b.normal.dot(q - b.mean);
        out.point = b.mean;
        out.dist2 = e * e;
        return;
    }
    double best2 = std::numeric_limits<double>::max();
    for (const auto& p : b.points) {
        const double d2 = (p - q).squaredNorm();
        if (d2 < best2) {
            best2 = d2;
            out.point = p;
        }
    }
    out.dist2 = best2;
}

bool VoxelHashMap::match(const Eigen::Vector3d& q, Neighbor& out) const {
    const Eigen::Vector3d s = q * inv_size_;
    const Voxel c(static_cast<int>(std::floor(s.x())), static_cast<int>(std::floor(s.y())),
                  static_cast<int>(std::floor(s.z())));
    if (const auto it = voxels_.find(c); it != voxels_.end()) {
        answer(it->second, q, out);
        return true;
    }
    // Empty voxel: the occupied neighbour (of the 7 nearest) whose mean is closest
    const Voxel side((s.x() - c.x() < 0.5) ? -1 : 1, (s.y() - c.y() < 0.5) ? -1 : 1, (s.z() - c.z() < 0.5) ? -1 : 1);
    const Bucket* best = nullptr;
    double best2 = std::numeric_limits<double>::max();
    for (int m = 1; m < 8; ++m) {
        const auto it = voxels_.find(c + Voxel((m & 1) ? side.x() : 0, (m & 2) ? side.y() : 0, (m & 4) ? side.z() : 0));
        if (it == voxels_.end()) continue;
        const double d2 = (it->second.mean - q).squaredNorm();
        if (d2 < best2) best2 = d2, best = &it->second;
    }
    if (!best) return false;
    answer(*best, q, out);
    return true;
}

Points VoxelHashMap::points() const {
    Points out;
    out.reserve(pointCount());
    for (const auto& [v, bucket] : voxels_) out.insert(out.end(), bucket.points.begin(), bucket.points.end());
    return out;
}

}  // namespace sitewalk::core::slam
