#include "core/review/mcap_recording.hpp"

#include <cerrno>
#include <cstring>

#include "core/review/foxglove_messages.hpp"
#include "core/review/foxglove_schemas.hpp"
#include "core/review/mcap_export.hpp"

namespace sitewalk::core::review {

using namespace foxglove_json;

McapRecording::McapRecording(const std::filesystem::path& path, McapRecordingOptions options)
    : path_(path), options_(options), file_(std::fopen(path.c_str(), "wb"), &std::fclose) {
    if (!file_)
        throw McapError("Cannot write the recording " + path.string() + ": " + std::strerror(errno) +
                        ". Choose a folder you may write to.");
    McapWriter::Options wo;
    wo.chunk_bytes = options_.chunk_bytes;
    wo.chunk_ns = static_cast<std::uint64_t>(std::max(0.0, options_.chunk_seconds) * 1e9);
    wo.sink = [this](std::string_view bytes) {
        // Flushed to the system at once: a process killed later leaves these bytes in the file.
        if (std::fwrite(bytes.data(), 1, bytes.size(), file_.get()) != bytes.size() || std::fflush(file_.get()) != 0)
            throw McapError("Cannot write the recording " + path_.string() + ": " + std::strerror(errno) +
                            ". Free some disk space and record again.");
        stats_.bytes += bytes.size();
    };
    writer_ = std::make_unique<McapWriter>(wo);
    std::map<FoxgloveType, std::uint16_t> schemas;
    const std::pair<const char*, FoxgloveType> channels[] = {
        {mcap_topic::kImage, FoxgloveType::CompressedImage}, {mcap_topic::kHazards, FoxgloveType::ImageAnnotations},
        {mcap_topic::kTf, FoxgloveType::FrameTransform},     {mcap_topic::kLidarPoints, FoxgloveType::PointCloud},
        {mcap_topic::kPath, FoxgloveType::SceneUpdate},      {mcap_topic::kVerdicts, FoxgloveType::Log},
        {mcap_topic::kStages, FoxgloveType::Log}};
    for (const auto& [topic, type] : channels) {
        auto it = schemas.find(type);
        if (it == schemas.end())
            it = schemas.emplace(type, writer_->addSchema(foxgloveSchemaName(type), "jsonschema", foxgloveJsonSchema(type))).first;
        channels_[topic] = writer_->addChannel(it->second, topic, "json");
    }
    // The header and channels are in the file before the first message.
    writer_->drain();
}

McapRecording::~McapRecording() {
    try {
        finish();
    } catch (const std::exception&) {
        // The file keeps what was written; the caller that wanted to know called finish().
    }
}

void McapRecording::add(const char* topic, std::uint64_t time, const nlohmann::json& message) {
    if (writer_->finished()) return;
    if (!any_message_ || time < stats_.start_ns) stats_.start_ns = time;
    if (!any_message_ || time > stats_.end_ns) stats_.end_ns = time;
    any_message_ = true;
    writer_->addMessage(channels_.at(topic), time, message.dump(), sequence_[topic]++);
    ++stats_.messages[topic];
}

void McapRecording::mountsAt(std::uint64_t time) {
    if (mounts_sent_ || !have_mounts_) return;
    mounts_sent_ = true;
    add(mcap_topic::kTf, time, frameTransform(time, kBaseFrame, kLidarFrame, base_T_lidar_));
    if (base_T_camera_) add(mcap_topic::kTf, time, frameTransform(time, kBaseFrame, kCameraFrame, *base_T_camera_));
}

void McapRecording::setMounts(const Pose3& base_T_lidar, const std::optional<Pose3>& base_T_camera) {
    std::lock_guard lock(mutex_);
    if (mounts_sent_) return;
    base_T_lidar_ = base_T_lidar;
    base_T_camera_ = base_T_camera;
    have_mounts_ = true;
}

void McapRecording::addSweep(const PointCloud& sweep, const Pose3& odom_T_base, const Pose3& map_T_odom) {
    std::vector<Eigen::Vector3f> points;
    std::vector<float> intensity;
    const bool with_i = sweep.intensity.size() == sweep.points.size();
    const std::size_t n = sweep.points.size(), keep = std::min(n, std::max<std::size_t>(1, options_.max_sweep_points));
    points.reserve(keep);
    // Evenly thinned: every k-th point keeps the sweep's whole pattern.
    const double step = n > 0 ? static_cast<double>(n) / static_cast<double>(keep) : 1;
    for (std::size_t i = 0; i < keep && n > 0; ++i) {
        const auto k = static_cast<std::size_t>(static_cast<double>(i) * step);
        points.push_back(sweep.points[k]);
        if (with_i) intensity.push_back(sweep.intensity[k]);
    }
    const std::uint64_t t = timeOf(sweep.stamp);
    const nlohmann::json cloud = pointCloud(t, kLidarFrame, points, intensity);
    std::lock_guard lock(mutex_);
    now_ = std::max(now_, t);
    mountsAt(t);
    add(mcap_topic::kTf, t, frameTransform(t, kMapFrame, kOdomFrame, map_T_odom));
    add(mcap_topic::kTf, t, frameTransform(t, kOdomFrame, kBaseFrame, odom_T_base));
    add(mcap_topic::kLidarPoints, t, cloud);
}

void McapRecording::addFrame(const FrameRecord& frame, std::span<const std::uint8_t> jpeg) {
    const std::uint64_t t = timeOf(frame.stamp);
    const nlohmann::json image = compressedImage(t, std::vector<std::uint8_t>(jpeg.begin(), jpeg.end()));
    std::lock_guard lock(mutex_);
    now_ = std::max(now_, t);
    mountsAt(t);
    add(mcap_topic::kImage, t, image);
    if (frame.pose) {
        const Eigen::Vector3d p = frame.pose->translation();
        path_points_.push_back({{"x", p.x()}, {"y", p.y()}, {"z", p.z()}});
        add(mcap_topic::kPath, t, walkUpdate(t, path_points_, *frame.pose));
    }
}

void McapRecording::addVerdict(const FrameTrace& trace) {
    const std::uint64_t frame_time = timeOf(trace.frame.stamp);
    std::lock_guard lock(mutex_);
    const std::uint64_t t = std::max(now_, frame_time);
    const auto verdict = verdictLog(t, trace);
    if (!verdict) return;
    // The box carries its frame's stamp, so Foxglove draws it over that image.
    add(mcap_topic::kHazards, t, hazardAnnotations(frame_time, trace));
    add(mcap_topic::kVerdicts, t, *verdict);
}

void McapRecording::addStageEvent(const std::string& message, const std::string& name, int level) {
    std::lock_guard lock(mutex_);
    add(mcap_topic::kStages, now_, logEntry(now_, level, message, name));
}

void McapRecording::finish() {
    std::lock_guard lock(mutex_);
    if (writer_->finished()) return;
    writer_->finish();
    file_.reset();
}

McapRecordingStats McapRecording::stats() const {
    std::lock_guard lock(mutex_);
    return stats_;
}

}  // namespace sitewalk::core::review
