#include "synthetic_scene.hpp"

#include <cmath>
#include <limits>

namespace sitewalk::core::slam::test {

double SyntheticScene::raycast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_range) const {
    double best = std::numeric_limits<double>::max();
    for (const Box& b : boxes) {
        double tn = -std::numeric_limits<double>::max(), tf = std::numeric_limits<double>::max();
        bool miss = false;
        for (int a = 0; a < 3; ++a) {
            if (std::abs(d[a]) < 1e-12) {
                if (o[a] < b.lo[a] || o[a] > b.hi[a]) miss = true;
                continue;
            }
            double t1 = (b.lo[a] - o[a]) / d[a], t2 = (b.hi[a] - o[a]) / d[a];
            if (t1 > t2) std::swap(t1, t2);
            tn = std::max(tn, t1);
            tf = std::min(tf, t2);
        }
        if (miss || tn > tf) continue;
        const double t = b.room ? tf : tn;
        if (t > 1e-6 && t < best) best = t;
    }
    return best <= max_range ? best : -1.0;
}

SyntheticScene SyntheticScene::room() {
    SyntheticScene s;
    s.boxes.push_back({{-6, -4, 0}, {6, 4, 3}, true});
    s.boxes.push_back({{2, 1.5, 0}, {3.2, 2.5, 1.0}});      // crate
    s.boxes.push_back({{-4.5, -3.5, 0}, {-3.5, -1.0, 2.0}});  // shelf
    s.boxes.push_back({{-1.0, 2.8, 0}, {-0.6, 3.2, 3}});    // pillar
    s.boxes.push_back({{4.5, -3.0, 0}, {5.5, -2.0, 0.6}});  // low box
    s.boxes.push_back({{0.5, -2.2, 0.8}, {1.5, -1.8, 0.9}}); // table top
    s.boxes.push_back({{-2.5, -1.0, 0}, {-2.0, -0.5, 1.4}});  // post
    return s;
}

SyntheticScene SyntheticScene::corridorLoop() {
    SyntheticScene s;
    s.boxes.push_back({{-14, -9, 0}, {14, 9, 3}, true});   // outer walls
    s.boxes.push_back({{-12, -7, 0}, {12, 7, 3}});         // inner block
    // Things along the corridor, irregularly spaced so no stretch looks like another
    const double xs[] = {-10.3, -6.1, -1.7, 2.9, 8.4};
    for (int i = 0; i < 5; ++i) {
        s.boxes.push_back({{xs[i], 8.3, 0}, {xs[i] + 0.4 + 0.1 * i, 9, 1.0 + 0.3 * i}});
        s.boxes.push_back({{-xs[i] - 0.5, -9, 0}, {-xs[i], -8.4 + 0.05 * i, 0.7 + 0.2 * i}});
    }
    s.boxes.push_back({{13.4, -3.1, 0}, {14, -2.2, 1.5}});
    s.boxes.push_back({{13.5, 2.4, 0}, {14, 3.6, 2.0}});
    s.boxes.push_back({{-14, 0.8, 0}, {-13.5, 1.3, 2.5}});
    s.boxes.push_back({{-14, -4.0, 0}, {-13.3, -3.0, 1.2}});
    return s;
}

PointCloud simulateSweep(const SyntheticScene& scene, const Trajectory& trajectory, double t,
                         const ScanPattern& pattern, std::mt19937& rng) {
    PointCloud cloud;
    cloud.stamp = Timestamp::fromSeconds(t);
    cloud.reserve(static_cast<std::size_t>(pattern.rings * pattern.columns));
    std::normal_distribution<double> noise(0.0, pattern.range_noise);
    for (int c = 0; c < pattern.columns; ++c) {
        const double dt = pattern.period * c / pattern.columns;
        const Pose3 T = trajectory(t + dt);
        const double az = 2 * M_PI * c / pattern.columns;
        for (int r = 0; r < pattern.rings; ++r) {
            const double el = (pattern.min_elevation_deg +
                               (pattern.max_elevation_deg - pattern.min_elevation_deg) * r / (pattern.rings - 1)) *
                              M_PI / 180.0;
            const Eigen::Vector3d dir_s(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
            const double range = scene.raycast(T.translation(), T.rotation() * dir_s, pattern.max_range);
            if (range < 0) continue;
            const double measured = range + noise(rng);
            cloud.points.push_back((dir_s * measured).cast<float>());
            cloud.time_offset.push_back(static_cast<float>(dt));
            cloud.intensity.push_back(1.f);
            cloud.ring.push_back(static_cast<std::uint16_t>(r));
        }
    }
    return cloud;
}

static Pose3 withGait(double x, double y, double yaw, double t) {
    // Trot vibration: ~2 Hz bounce and sway, a degree of roll and pitch
    const double z = 0.45 + 0.01 * std::sin(2 * M_PI * 2.0 * t);
    const double roll = 0.015 * std::sin(2 * M_PI * 2.0 * t + 0.3);
    const double pitch = 0.012 * std::sin(2 * M_PI * 4.0 * t);
    Pose3 T = Pose3::Identity();
    T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    T.translation() = Eigen::Vector3d(x, y, z);
    return T;
}

Pose3 roomTrajectory(double t) {
    const double x = -3.0 + 0.5 * t;
    const double y = 1.2 * std::sin(0.35 * t);
    const double yaw = std::atan2(1.2 * 0.35 * std::cos(0.35 * t), 0.5);
    return withGait(x, y, yaw, t);
}

// A rounded rectangle along the corridor's centre line (x = +-13, y = +-8), 1 m/s.
static constexpr double kHalfX = 13, kHalfY = 8, kCorner = 1.0, kSpeed = 1.0;

double corridorLoopDuration() {
    const double straight = 4 * (kHalfX - kCorner) + 4 * (kHalfY - kCorner);
    return (straight + 2 * M_PI * kCorner) / kSpeed;
}

Pose3 corridorTrajectory(double t) {
    double s = std::fmod(std::max(0.0, t) * kSpeed, corridorLoopDuration() * kSpeed);
    // Segments: start at (0, -8) heading +x, counter-clockwise
    const double lx = 2 * (kHalfX - kCorner), ly = 2 * (kHalfY - kCorner), arc = 0.5 * M_PI * kCorner;
    const double first = kHalfX - kCorner;
    auto corner = [&](double cx, double cy, double a0, double u) {
        const double a = a0 + u / kCorner;
        return withGait(cx + kCorner * std::cos(a), cy + kCorner * std::sin(a), a + M_PI / 2, t);
    };
    if (s < first) return withGait(s, -kHalfY, 0, t);
    s -= first;
    if (s < arc) return corner(kHalfX - kCorner, -kHalfY + kCorner, -M_PI / 2, s);
    s -= arc;
    if (s < ly) return withGait(kHalfX, -kHalfY + kCorner + s, M_PI / 2, t);
    s -= ly;
    if (s < arc) return corner(kHalfX - kCorner, kHalfY - kCorner, 0, s);
    s -= arc;
    if (s < lx) return withGait(kHalfX - kCorner - s, kHalfY, M_PI, t);
    s -= lx;
    if (s < arc) return corner(-kHalfX + kCorner, kHalfY - kCorner, M_PI / 2, s);
    s -= arc;
    if (s < ly) return withGait(-kHalfX, kHalfY - kCorner - s, -M_PI / 2, t);
    s -= ly;
    if (s < arc) return corner(-kHalfX + kCorner, -kHalfY + kCorner, M_PI, s);
    s -= arc;
    return withGait(-kHalfX + kCorner + s, -kHalfY, 0, t);
}

}  // namespace sitewalk::core::slam::test
