#pragma once
// The JSON bodies of the Foxglove messages SiteWalk writes to MCAP, one builder per kind of
// message, shared by the export of a stored inspection (mcap_export.hpp) and the live
// recording of a mission (mcap_recording.hpp) so both say the same thing the same way.
// Field names follow foxglove_schemas.hpp. Pure functions, any thread.
#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/store/records.hpp"
#include "core/types/pose.hpp"

namespace sitewalk::core::review::foxglove_json {

inline constexpr const char* kMapFrame = "map";
inline constexpr const char* kOdomFrame = "odom";
inline constexpr const char* kBaseFrame = "base_link";
inline constexpr const char* kCameraFrame = "camera";
inline constexpr const char* kLidarFrame = "lidar";

// Times in nanoseconds on the recording's clock; a negative stamp is 0.
std::uint64_t timeOf(Timestamp t);
nlohmann::json stamp(std::uint64_t ns);

// foxglove.FrameTransform: where `child` is in `parent`.
nlohmann::json frameTransform(std::uint64_t ns, const char* parent, const char* child, const Pose3& parent_T_child);
// foxglove.CompressedImage of a JPEG in the camera frame.
nlohmann::json compressedImage(std::uint64_t ns, const std::vector<std::uint8_t>& jpeg);
// foxglove.ImageAnnotations: the frame's hazard box (hazard_box.hpp) in pixels, or none.
nlohmann::json hazardAnnotations(std::uint64_t ns, const FrameTrace& t);
// foxglove.SceneUpdate of the walk so far (`path`: an array of {x,y,z}) and the robot at `pose`.
nlohmann::json walkUpdate(std::uint64_t ns, const nlohmann::json& path, const Pose3& pose);
// foxglove.Log of the verdict that counts (or of a failed assessment); none when there is neither.
std::optional<nlohmann::json> verdictLog(std::uint64_t ns, const FrameTrace& t);
// foxglove.Log.
nlohmann::json logEntry(std::uint64_t ns, int level, const std::string& message, const std::string& name);
// foxglove.PointCloud of float32 x y z (and intensity when `intensity` has one per point) in `frame`.
nlohmann::json pointCloud(std::uint64_t ns, const char* frame, const std::vector<Eigen::Vector3f>& points,
                          const std::vector<float>& intensity = {});

}  // namespace sitewalk::core::review::foxglove_json
