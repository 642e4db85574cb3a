#pragma once
// A pose in the export JSON: position in metres (exact) and yaw, pitch, roll in degrees
// rounded to 1e-6 deg, with yaw in [-180, 180). Rounded angles make an export, import,
// export cycle give the same digits although the store keeps a quaternion.
#include <nlohmann/json.hpp>
#include <optional>

#include "core/types/pose.hpp"

namespace sitewalk::core::review {

nlohmann::ordered_json poseToJson(const Pose3& pose);
std::optional<Pose3> poseFromJson(const nlohmann::ordered_json& j);

}  // namespace sitewalk::core::review
