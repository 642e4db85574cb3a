#include "core/types/pose.hpp"

#include <algorithm>

namespace sitewalk::core {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d m;
    m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return m;
}

Eigen::Matrix3d expSO3(const Eigen::Vector3d& phi) {
    const double theta = phi.norm();
    if (theta < 1e-10) return Eigen::Matrix3d::Identity() + skew(phi);
    return Eigen::AngleAxisd(theta, phi / theta).toRotationMatrix();
}

Eigen::Vector3d logSO3(const Eigen::Matrix3d& R) {
    const Eigen::AngleAxisd aa(R);
    return aa.angle() * aa.axis();
}

// Left Jacobian of SO(3); maps the translation part of the tangent vector.
static Eigen::Matrix3d leftJacobian(const Eigen::Vector3d& phi) {
    const double theta = phi.norm();
    const Eigen::Matrix3d K = skew(phi);
    if (theta < 1e-6) return Eigen::Matrix3d::Identity() + 0.5 * K;
    const double t2 = theta * theta;
    return Eigen::Matrix3d::Identity() + (1 - std::cos(theta)) / t2 * K +
           (theta - std::sin(theta)) / (t2 * theta) * K * K;
}

Pose3 exp(const Vector6d& xi) {
    const Eigen::Vector3d rho = xi.head<3>(), phi = xi.tail<3>();
    Pose3 T = Pose3::Identity();
    T.linear() = expSO3(phi);
    T.translation() = leftJacobian(phi) * rho;
    return T;
}

Vector6d log(const Pose3& T) {
    const Eigen::Vector3d phi = logSO3(T.rotation());
    Vector6d xi;
    xi.head<3>() = leftJacobian(phi).inverse() * T.translation();
    xi.tail<3>() = phi;
    return xi;
}

Pose3 interpolate(const Pose3& a, const Pose3& b, double t) {
    const Eigen::Quaterniond qa(a.rotation()), qb(b.rotation());
    Pose3 out = Pose3::Identity();
    out.linear() = qa.slerp(t, qb).toRotationMatrix();
    out.translation() = (1 - t) * a.translation() + t * b.translation();
    return out;
}

Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& R) {
    return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)), std::atan2(R(1, 0), R(0, 0))};
}

double wrapAngle(double a) {
    a = std::fmod(a + M_PI, 2 * M_PI);
    if (a <= 0) a += 2 * M_PI;
    return a - M_PI;
}

Pose2 toPose2(const Pose3& T) {
    const Eigen::Vector3d x_axis = T.rotation().col(0);
    return {T.translation().x(), T.translation().y(), std::atan2(x_axis.y(), x_axis.x())};
}

Pose3 toPose3(const Pose2& p, double z) {
    Pose3 T = Pose3::Identity();
    T.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(p.x, p.y, z);
    return T;
}

}  // namespace sitewalk::core
