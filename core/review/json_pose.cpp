#include "core/review/json_pose.hpp"

#include <cmath>

namespace sitewalk::core::review {
namespace {

constexpr double kDeg = 180.0 / M_PI;

double roundMicro(double v) {
    const double r = std::round(v * 1e6) / 1e6;
    return r == 0 ? 0.0 : r;  // never "-0"
}

}  // namespace

nlohmann::ordered_json poseToJson(const Pose3& pose) {
    const Eigen::Vector3d rpy = rollPitchYaw(pose.rotation()) * kDeg;
    double yaw = roundMicro(rpy.z());
    if (yaw >= 180.0) yaw = roundMicro(yaw - 360.0);
    const double pitch = roundMicro(rpy.y());
    const double roll = roundMicro(rpy.x());
    const Eigen::Vector3d t = pose.translation();
    auto clean = [](double v) { return v == 0 ? 0.0 : v; };
    return {{"x", clean(t.x())}, {"y", clean(t.y())}, {"z", clean(t.z())},
            {"yaw_deg", yaw}, {"pitch_deg", pitch}, {"roll_deg", roll}};
}

std::optional<Pose3> poseFromJson(const nlohmann::ordered_json& j) {
    if (!j.is_object()) return std::nullopt;
    for (const char* k : {"x", "y", "z", "yaw_deg", "pitch_deg", "roll_deg"})
        if (!j.contains(k) || !j[k].is_number()) return std::nullopt;
    Pose3 p = Pose3::Identity();
    p.linear() = (Eigen::AngleAxisd(j["yaw_deg"].get<double>() / kDeg, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(j["pitch_deg"].get<double>() / kDeg, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(j["roll_deg"].get<double>() / kDeg, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    p.translation() = Eigen::Vector3d(j["x"].get<double>(), j["y"].get<double>(), j["z"].get<double>());
    return p;
}

}  // namespace sitewalk::core::review
