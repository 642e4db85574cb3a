#include "core/slam/scan_context.hpp"

#include <algorithm>
#include <cmath>

namespace sitewalk::core::slam {

static double yawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

Eigen::Matrix3d levelToSensor(const Pose3& sensor_pose) {
    const Eigen::Matrix3d R = sensor_pose.rotation();
    const Eigen::Matrix3d heading = Eigen::AngleAxisd(yawOf(R), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return R.transpose() * heading;
}

Points levelled(const Points& sensor_points, const Pose3& sensor_pose) {
    const Eigen::Matrix3d to_level = levelToSensor(sensor_pose).transpose();
    Points out(sensor_points.size());
    for (std::size_t i = 0; i < sensor_points.size(); ++i) out[i] = to_level * sensor_points[i];
    return out;
}

ScanContext makeScanContext(const Points& points, const ScanContextConfig& c) {
    ScanContext d;
    d.cells = Eigen::MatrixXf::Zero(c.rings, c.sectors);
    const double ring_width = c.max_radius / c.rings;
    const double sector_width = 2 * M_PI / c.sectors;
    for (const Eigen::Vector3d& p : points) {
        const double r = p.head<2>().norm();
        if (!std::isfinite(r) || r < c.min_radius || r >= c.max_radius) continue;
        double a = std::atan2(p.y(), p.x());
        if (a < 0) a += 2 * M_PI;
        const int ring = std::min(c.rings - 1, static_cast<int>(r / ring_width));
        const int sector = std::min(c.sectors - 1, static_cast<int>(a / sector_width));
        const float h = static_cast<float>(std::max(0.01, p.z() + c.height_offset));
        float& cell = d.cells(ring, sector);
        cell = std::max(cell, h);
    }
    d.ring_key = d.cells.rowwise().mean();
    return d;
}

ScanContextMatch compareScanContexts(const ScanContext& q, const ScanContext& cand) {
    ScanContextMatch best;
    if (q.empty() || cand.empty() || q.cells.rows() != cand.cells.rows() || q.cells.cols() != cand.cells.cols())
        return best;
    const int n = static_cast<int>(q.cells.cols());
    const Eigen::VectorXf qn = q.cells.colwise().norm(), cn = cand.cells.colwise().norm();
    for (int s = 0; s < n; ++s) {
        double sum = 0;
        int count = 0;
        for (int j = 0; j < n; ++j) {
            const int k = (j + s) % n;
            const float a = qn(j), b = cn(k);
            if (a == 0 && b == 0) continue;
            ++count;
            // A column seen in one visit and empty in the other is as unlike as it gets
            if (a == 0 || b == 0) {
                sum += 1.0;
                continue;
            }
            sum += 1.0 - q.cells.col(j).dot(cand.cells.col(k)) / (a * b);
        }
        const double dist = count ? sum / count : 1.0;
        if (dist < best.distance) {
            best.distance = dist;
            best.shift = s;
        }
    }
    const int signed_shift = best.shift > n / 2 ? best.shift - n : best.shift;
    best.yaw = 2 * M_PI * signed_shift / n;
    return best;
}

void ScanContextDatabase::add(int id, ScanContext descriptor) { entries_.push_back({id, std::move(descriptor)}); }

void ScanContextDatabase::remove(int id) {
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(), [id](const Entry& e) { return e.id == id; }),
                   entries_.end());
}

const ScanContext* ScanContextDatabase::find(int id) const {
    for (const Entry& e : entries_)
        if (e.id == id) return &e.descriptor;
    return nullptr;
}

std::vector<ScanContextDatabase::Candidate> ScanContextDatabase::rank(const ScanContext& q, std::vector<int>& pool,
                                                                      int max_results) const {
    std::vector<Candidate> out;
    if (q.empty()) return out;
    // Ring keys first: a linear scan is cheap for the few thousand keyframes of a site
    auto keyDistance = [&](int i) { return (entries_[static_cast<std::size_t>(i)].descriptor.ring_key - q.ring_key).squaredNorm(); };
    const std::size_t keep = std::min<std::size_t>(pool.size(), static_cast<std::size_t>(std::max(1, config_.candidates)));
    std::partial_sort(pool.begin(), pool.begin() + static_cast<std::ptrdiff_t>(keep), pool.end(),
                      [&](int a, int b) { return keyDistance(a) < keyDistance(b); });
    for (std::size_t i = 0; i < keep; ++i) {
        const Entry& e = entries_[static_cast<std::size_t>(pool[i])];
        const ScanContextMatch m = compareScanContexts(q, e.descriptor);
        if (m.distance <= config_.max_distance) out.push_back({e.id, m});
    }
    std::sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) { return a.match.distance < b.match.distance; });
    if (static_cast<int>(out.size()) > max_results) out.resize(static_cast<std::size_t>(std::max(0, max_results)));
    return out;
}

}  // namespace sitewalk::core::slam
