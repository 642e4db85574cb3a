#include "core/review/foxglove_messages.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstring>

#include "core/review/foxglove_schemas.hpp"
#include "core/review/hazard_box.hpp"
#include "core/review/inspection_snapshot.hpp"
#include "core/review/text_codec.hpp"

namespace sitewalk::core::review::foxglove_json {
namespace {

using nlohmann::json;

json colour(double r, double g, double b, double a = 1.0) { return {{"r", r}, {"g", g}, {"b", b}, {"a", a}}; }
json vec3(const Eigen::Vector3d& v) { return {{"x", v.x()}, {"y", v.y()}, {"z", v.z()}}; }
json quat(const Eigen::Quaterniond& q) { return {{"x", q.x()}, {"y", q.y()}, {"z", q.z()}, {"w", q.w()}}; }
json pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
    return {{"position", vec3(p)}, {"orientation", quat(q)}};
}

}  // namespace

std::uint64_t timeOf(Timestamp t) { return t.ns < 0 ? 0 : static_cast<std::uint64_t>(t.ns); }

json stamp(std::uint64_t ns) { return {{"sec", ns / 1'000'000'000u}, {"nsec", ns % 1'000'000'000u}}; }

json frameTransform(std::uint64_t ns, const char* parent, const char* child, const Pose3& T) {
    const Eigen::Quaterniond q(T.rotation());
    return {{"timestamp", stamp(ns)}, {"parent_frame_id", parent}, {"child_frame_id", child},
            {"translation", vec3(T.translation())}, {"rotation", quat(q)}};
}

json compressedImage(std::uint64_t ns, const std::vector<std::uint8_t>& jpeg) {
    return {{"timestamp", stamp(ns)}, {"frame_id", kCameraFrame}, {"data", base64Encode(jpeg)}, {"format", "jpeg"}};
}

json hazardAnnotations(std::uint64_t ts, const FrameTrace& t) {
    json points = json::array(), texts = json::array();
    if (const auto hb = hazardBox(t); hb && t.frame.width > 0 && t.frame.height > 0) {
        const double W = t.frame.width, H = t.frame.height;
        const BoxColour c = boxColour(hb->tone), tc = boxTextColour(hb->tone);
        const json col = colour(c.r / 255.0, c.g / 255.0, c.b / 255.0);
        points.push_back({{"timestamp", stamp(ts)},
                          {"type", foxglove::kPointsLineLoop},
                          {"points", json::array({{{"x", hb->box.x0 * W}, {"y", hb->box.y0 * H}},
                                                  {{"x", hb->box.x1 * W}, {"y", hb->box.y0 * H}},
                                                  {{"x", hb->box.x1 * W}, {"y", hb->box.y1 * H}},
                                                  {{"x", hb->box.x0 * W}, {"y", hb->box.y1 * H}}})},
                          {"outline_color", col},
                          {"outline_colors", json::array()},
                          {"fill_color", colour(0, 0, 0, 0)},
                          {"thickness", std::max(2.0, W / 320)}});
        texts.push_back({{"timestamp", stamp(ts)},
                         {"position", {{"x", hb->box.x0 * W}, {"y", std::max(0.0, hb->box.y0 * H - 4)}}},
                         {"text", boxLabel(*hb)},
                         {"font_size", std::max(12.0, H / 36)},
                         {"text_color", colour(tc.r / 255.0, tc.g / 255.0, tc.b / 255.0)},
                         {"background_color", col}});
    }
    return {{"circles", json::array()}, {"points", points}, {"texts", texts}};
}

json walkUpdate(std::uint64_t ts, const json& path, const Pose3& T) {
    const Eigen::Quaterniond q(T.rotation());
    json line = {{"type", foxglove::kLineStrip},
                 {"pose", pose(Eigen::Vector3d::Zero())},
                 {"thickness", 0.05},
                 {"scale_invariant", false},
                 {"points", path},
                 {"color", colour(0.1, 0.45, 0.9)},
                 {"colors", json::array()},
                 {"indices", json::array()}};
    json robot = {{"pose", pose(T.translation(), q)}, {"size", vec3({0.3, 0.3, 0.3})}, {"color", colour(0.1, 0.45, 0.9)}};
    return {{"deletions", json::array()},
            {"entities", json::array({{{"timestamp", stamp(ts)},
                                       {"frame_id", kMapFrame},
                                       {"id", "walk"},
                                       {"lifetime", {{"sec", 0}, {"nsec", 0}}},
                                       {"frame_locked", false},
                                       {"metadata", json::array()},
                                       {"lines", json::array({line})},
                                       {"spheres", json::array({robot})},
                                       {"texts", json::array()}}})}};
}

json logEntry(std::uint64_t ns, int level, const std::string& message, const std::string& name) {
    return {{"timestamp", stamp(ns)}, {"level", level}, {"message", message}, {"name", name}, {"file", ""}, {"line", 0}};
}

std::optional<json> verdictLog(std::uint64_t ts, const FrameTrace& t) {
    if (const auto label = effectiveLabel(t)) {
        std::string msg = "Frame " + std::to_string(t.frame.index) + ": " + toString(*label);
        const int level = *label == SafetyLabel::Unsafe ? foxglove::kLogWarning : foxglove::kLogInfo;
        if (t.override_) {
            msg += " (set by " + t.override_->who + ": " + t.override_->reason + ")";
        } else if (t.assessment) {
            if (t.assessment->severity > 0) msg += ", severity " + std::to_string(t.assessment->severity);
            if (t.assessment->status == AssessmentStatus::Held) msg += ", held for the inspector";
            if (!t.assessment->reason.empty()) msg += ": " + t.assessment->reason;
        }
        return logEntry(ts, level, msg, "verdict");
    }
    if (t.assessment && t.assessment->status == AssessmentStatus::Failed)
        return logEntry(ts, foxglove::kLogError, "Frame " + std::to_string(t.frame.index) + ": the assessment failed",
                        "verdict");
    return std::nullopt;
}

json pointCloud(std::uint64_t ns, const char* frame, const std::vector<Eigen::Vector3f>& points,
                const std::vector<float>& intensity) {
    const bool with_i = !intensity.empty() && intensity.size() == points.size();
    const std::size_t stride = with_i ? 16 : 12;
    std::vector<std::uint8_t> data(points.size() * stride);
    for (std::size_t i = 0; i < points.size(); ++i) {
        std::memcpy(data.data() + stride * i, points[i].data(), 12);
        if (with_i) std::memcpy(data.data() + stride * i + 12, &intensity[i], 4);
    }
    json fields = json::array();
    for (int k = 0; k < 3; ++k)
        fields.push_back({{"name", std::string(1, static_cast<char>('x' + k))}, {"offset", 4 * k}, {"type", foxglove::kFloat32}});
    if (with_i) fields.push_back({{"name", "intensity"}, {"offset", 12}, {"type", foxglove::kFloat32}});
    return {{"timestamp", stamp(ns)}, {"frame_id", frame}, {"pose", pose(Eigen::Vector3d::Zero())},
            {"point_stride", stride}, {"fields", fields}, {"data", base64Encode(data)}};
}

}  // namespace sitewalk::core::review::foxglove_json
