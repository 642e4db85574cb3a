#pragma once
// Rigid transforms: SE(3) as Eigen::Isometry3d with exp/log (Debian 12 has no Sophus),
// and the planar SE(2) pose the navigation works in.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace sitewalk::core {

using Pose3 = Eigen::Isometry3d;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// Tangent vector order: (rho = translation part, phi = rotation part).
Pose3 exp(const Vector6d& xi);
Vector6d log(const Pose3& T);
Eigen::Matrix3d skew(const Eigen::Vector3d& v);
// Rotation-vector exponential / logarithm (SO(3)).
Eigen::Matrix3d expSO3(const Eigen::Vector3d& phi);
Eigen::Vector3d logSO3(const Eigen::Matrix3d& R);
// Geodesic interpolation between two poses, t in [0, 1].
Pose3 interpolate(const Pose3& a, const Pose3& b, double t);
// Keeps an angle in (-pi, pi].
double wrapAngle(double a);
// Roll, pitch and yaw (rad) of R = Rz(yaw) Ry(pitch) Rx(roll); pitch in [-pi/2, pi/2].
Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& R);

struct Pose2 {
    double x = 0, y = 0, yaw = 0;

    Pose2 compose(const Pose2& o) const {
        const double c = std::cos(yaw), s = std::sin(yaw);
        return {x + c * o.x - s * o.y, y + s * o.x + c * o.y, wrapAngle(yaw + o.yaw)};
    }
    Pose2 inverse() const {
        const double c = std::cos(yaw), s = std::sin(yaw);
        return {-c * x - s * y, s * x - c * y, -yaw};
    }
    double distanceTo(const Pose2& o) const { return std::hypot(o.x - x, o.y - y); }
};

// Planar projection of a 3D pose (x, y, yaw) and the lift back with z = 0, no roll or pitch.
Pose2 toPose2(const Pose3& T);
Pose3 toPose3(const Pose2& p, double z = 0.0);

}  // namespace sitewalk::core
