#include "core/review/mcap_export.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>

#include "core/review/foxglove_messages.hpp"
#include "core/review/foxglove_schemas.hpp"
#include "core/review/hazard_box.hpp"
#include "core/review/mcap_writer.hpp"
#include "core/review/report_exporters.hpp"
#include "core/review/text_codec.hpp"
#include "core/slam/map_io.hpp"
#include "core/store/inside_folder.hpp"

namespace sitewalk::core::review {
namespace {

using nlohmann::json;

using namespace foxglove_json;

json colour(double r, double g, double b, double a = 1.0) { return {{"r", r}, {"g", g}, {"b", b}, {"a", a}}; }
json vec3(const Eigen::Vector3d& v) { return {{"x", v.x()}, {"y", v.y()}, {"z", v.z()}}; }
json pose(const Eigen::Vector3d& p) {
    return {{"position", vec3(p)}, {"orientation", {{"x", 0.0}, {"y", 0.0}, {"z", 0.0}, {"w", 1.0}}}};
}
json zeroDuration() { return {{"sec", 0}, {"nsec", 0}}; }

// A severity's colour on the map: red for 4-5, amber for 3, yellow below.
json severityColour(int severity) {
    if (severity >= 4) return colour(0.86, 0.15, 0.15, 0.8);
    if (severity == 3) return colour(0.96, 0.62, 0.04, 0.8);
    return colour(0.95, 0.85, 0.2, 0.8);
}

struct Pending {
    std::uint16_t channel = 0;
    std::uint64_t time = 0;
    std::string data;
};

std::vector<Eigen::Vector3f> mapPoints(const InspectionSnapshot& s, std::size_t max_points) {
    std::filesystem::path newest;
    for (const MapFileRecord& f : s.map_files)
        if (f.kind == MapFileKind::PointsPcd)
            if (auto p = insideFolder(s.dir, f.path); !p.empty()) newest = p;
    std::vector<Eigen::Vector3f> points;
    if (newest.empty() || !slam::readPcd(newest, points, nullptr)) return {};
    if (max_points > 0 && points.size() > max_points) {
        // Evenly thinned: every k-th point keeps the map's extent and density pattern.
        std::vector<Eigen::Vector3f> kept;
        kept.reserve(max_points);
        const double step = static_cast<double>(points.size()) / static_cast<double>(max_points);
        for (std::size_t i = 0; i < max_points; ++i) kept.push_back(points[static_cast<std::size_t>(i * step)]);
        points = std::move(kept);
    }
    return points;
}

}  // namespace

std::string exportMcap(const InspectionSnapshot& s, const ProgressFn& progress, const McapExportOptions& options) {
    McapWriter::Options wo;
    wo.chunk_bytes = options.chunk_bytes;
    McapWriter w(wo);
    std::map<FoxgloveType, std::uint16_t> schema_ids;
    auto schema = [&](FoxgloveType t) {
        auto it = schema_ids.find(t);
        if (it == schema_ids.end())
            it = schema_ids.emplace(t, w.addSchema(foxgloveSchemaName(t), "jsonschema", foxgloveJsonSchema(t))).first;
        return it->second;
    };
    std::vector<Pending> pending;
    std::map<std::string, std::vector<std::size_t>> by_topic;  // topic -> its messages, for channels made at the end
    auto add = [&](const char* topic, std::uint64_t time, const json& j) {
        by_topic[topic].push_back(pending.size());
        pending.push_back({0, time, j.dump()});
    };

    const std::uint64_t start = s.frames.empty() ? 0 : timeOf(s.frames.front().frame.stamp);
    std::uint64_t end = start;
    for (const auto& t : s.frames) end = std::max(end, timeOf(t.frame.stamp));

    // Frames: image, its hazard box, the robot's pose and the walk so far, the verdict.
    json path_points = json::array();
    bool any_pose = false;
    const int total = static_cast<int>(s.frames.size());
    for (int i = 0; i < total; ++i) {
        if (progress && i % 8 == 0 && !progress(i, total + 1)) return {};
        const FrameTrace& t = s.frames[static_cast<std::size_t>(i)];
        const std::uint64_t ts = timeOf(t.frame.stamp);
        const std::vector<std::uint8_t> jpeg = s.readImage(t.frame);
        if (!jpeg.empty()) {
            add(mcap_topic::kImage, ts, compressedImage(ts, jpeg));
            add(mcap_topic::kHazards, ts, hazardAnnotations(ts, t));
        }
        if (t.frame.pose) {
            const Pose3& T = *t.frame.pose;
            if (!any_pose) {
                // The store keeps the corrected (map-frame) pose only: odom coincides with map.
                add(mcap_topic::kTf, start, frameTransform(start, kMapFrame, kOdomFrame, Pose3::Identity()));
                any_pose = true;
            }
            add(mcap_topic::kTf, ts, frameTransform(ts, kOdomFrame, kBaseFrame, T));
            path_points.push_back(vec3(T.translation()));
            add(mcap_topic::kPath, ts, walkUpdate(ts, path_points, T));
        }
        if (const auto verdict = verdictLog(ts, t)) add(mcap_topic::kVerdicts, ts, *verdict);
        if (t.skip) {
            add(mcap_topic::kStages, ts,
                logEntry(ts, foxglove::kLogInfo, "Frame " + std::to_string(t.frame.index) + " skipped: " + t.skip->reason,
                         "selection"));
        }
    }

    // The model calls, each at its frame's time (the report's at the end of the walk).
    for (const auto& [id, call] : s.calls) {
        std::uint64_t ts = end;
        std::string what;
        if (call.frame_id)
            if (const FrameTrace* t = s.frameById(*call.frame_id)) {
                ts = timeOf(t->frame.stamp);
                what = " for frame " + std::to_string(t->frame.index);
            }
        char ms[32];
        std::snprintf(ms, sizeof ms, "%.0f ms", call.duration_ms);
        std::string msg = std::string(toString(call.stage)) + what + ": " + call.model + ", " + ms;
        if (!call.error.empty()) msg += ", failed: " + call.error;
        add(mcap_topic::kStages, ts,
            logEntry(ts, call.error.empty() ? foxglove::kLogInfo : foxglove::kLogError, msg, toString(call.stage)));
    }

    // Placed findings, once at the start, so they show wherever a reader seeks.
    json entities = json::array();
    const auto views = findingViews(s);
    for (const FindingView& v : views) {
        const FindingRecord& f = *v.finding;
        if (!f.place || f.place->kind == PlacementKind::Bearing || f.status == FindingStatus::FalseAlarm) continue;
        const double d = std::max(0.3, 2 * f.place->uncertainty_m);
        const std::string title = findingLabel(v.number) + " " + f.title;
        entities.push_back({{"timestamp", stamp(start)},
                            {"frame_id", kMapFrame},
                            {"id", "finding-" + std::to_string(f.id)},
                            {"lifetime", zeroDuration()},
                            {"frame_locked", false},
                            {"metadata", json::array({{{"key", "severity"}, {"value", std::to_string(f.severity)}},
                                                      {{"key", "status"}, {"value", statusText(f.status)}},
                                                      {{"key", "category"}, {"value", categoryText(f.category)}}})},
                            {"lines", json::array()},
                            {"spheres", json::array({{{"pose", pose(f.place->position)},
                                                      {"size", vec3({d, d, d})},
                                                      {"color", severityColour(f.severity)}}})},
                            {"texts", json::array({{{"pose", pose(f.place->position + Eigen::Vector3d(0, 0, d))},
                                                    {"billboard", true},
                                                    {"font_size", 14},
                                                    {"scale_invariant", true},
                                                    {"color", colour(1, 1, 1)},
                                                    {"text", title}}})}});
    }
    if (!entities.empty()) add(mcap_topic::kFindings, start, {{"deletions", json::array()}, {"entities", entities}});

    // The LiDAR map, once.
    if (const auto points = mapPoints(s, options.max_map_points); !points.empty())
        add(mcap_topic::kMapPoints, start, pointCloud(start, kMapFrame, points));

    // Channels in a fixed order, each with its schema.
    const std::pair<const char*, FoxgloveType> channels[] = {
        {mcap_topic::kImage, FoxgloveType::CompressedImage}, {mcap_topic::kHazards, FoxgloveType::ImageAnnotations},
        {mcap_topic::kTf, FoxgloveType::FrameTransform},     {mcap_topic::kMapPoints, FoxgloveType::PointCloud},
        {mcap_topic::kPath, FoxgloveType::SceneUpdate},      {mcap_topic::kFindings, FoxgloveType::SceneUpdate},
        {mcap_topic::kVerdicts, FoxgloveType::Log},          {mcap_topic::kStages, FoxgloveType::Log}};
    for (const auto& [topic, type] : channels) {
        const auto it = by_topic.find(topic);
        if (it == by_topic.end()) continue;
        const std::uint16_t id = w.addChannel(schema(type), topic, "json");
        for (std::size_t k : it->second) pending[k].channel = id;
    }
    std::stable_sort(pending.begin(), pending.end(), [](const Pending& a, const Pending& b) { return a.time < b.time; });
    std::map<std::uint16_t, std::uint32_t> sequence;
    for (const Pending& m : pending) w.addMessage(m.channel, m.time, m.data, sequence[m.channel]++);
    if (progress && !progress(total + 1, total + 1)) return {};
    return w.finish();
}

}  // namespace sitewalk::core::review
