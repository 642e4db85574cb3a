#pragma once
// A live MCAP recording of a mission for Foxglove, written to its file while the robot walks
// (sitewalk-cli mission --record, the console's "Record for Foxglove"). Channels, JSON with
// Foxglove schemas (foxglove_messages.hpp), on the robot's clock:
//   /camera/image/compressed  foxglove.CompressedImage   each stored frame's JPEG
//   /camera/hazards           foxglove.ImageAnnotations  each verdict's hazard box (empty when none),
//                                                        stamped with its frame's time
//   /tf                       foxglove.FrameTransform    base_link->lidar (and ->camera) once; per sweep
//                                                        map->odom (SLAM's correction then) and odom->base_link
//   /lidar/points             foxglove.PointCloud        every sweep in the lidar frame, evenly thinned
//                                                        to max_sweep_points
//   /walk/path                foxglove.SceneUpdate       the walk so far, per posed frame
//   /inspection/verdicts      foxglove.Log               each verdict as the analysis gives it
//   /inspection/stages        foxglove.Log               each stage started and frame skipped
// Verdicts and stage events arrive after their frame: they are logged at the newest time the
// recording has seen. Each chunk goes to the file, flushed, once it spans chunk_seconds or
// chunk_bytes; finish() writes the summary and index. A process killed before leaves a file
// without them: a streaming reader still reads every chunk written before.
// Thread-safe: sweeps, frames and verdicts may come from different threads.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>

#include "core/review/mcap_export.hpp"
#include "core/review/mcap_writer.hpp"
#include "core/store/records.hpp"
#include "core/types/point_cloud.hpp"
#include "core/types/pose.hpp"

namespace sitewalk::core::review {

namespace mcap_topic {
inline constexpr const char* kLidarPoints = "/lidar/points";
}  // namespace mcap_topic

struct McapRecordingOptions {
    std::size_t max_sweep_points = 4096;  // a larger sweep is thinned evenly to this many points
    std::size_t chunk_bytes = 1u << 20;
    double chunk_seconds = 1.0;           // robot-clock seconds a chunk spans at most
};

struct McapRecordingStats {
    std::map<std::string, std::uint64_t> messages;  // per topic
    std::uint64_t start_ns = 0, end_ns = 0;         // first and last log time
    std::uint64_t bytes = 0;                        // in the file so far
};

class McapRecording {
public:
    // Creates (or replaces) `path` and writes the header, schemas and channels. Throws McapError
    // with a sentence when the file cannot be written.
    explicit McapRecording(const std::filesystem::path& path, McapRecordingOptions options = {});
    ~McapRecording();  // finishes the file if finish() was not called
    McapRecording(const McapRecording&) = delete;
    McapRecording& operator=(const McapRecording&) = delete;

    // The sensors' mounts on the base (the camera's when known), published once with the
    // first message after.
    void setMounts(const Pose3& base_T_lidar, const std::optional<Pose3>& base_T_camera = std::nullopt);
    // A sweep in the sensor frame, stamped at its start, with the odometry then and SLAM's
    // map <- odom correction after it.
    void addSweep(const PointCloud& sweep, const Pose3& odom_T_base, const Pose3& map_T_odom);
    // A stored frame and its JPEG; a posed frame extends the walk.
    void addFrame(const FrameRecord& frame, std::span<const std::uint8_t> jpeg);
    // The analysis's verdict on a frame (its latest assessment in `t`).
    void addVerdict(const FrameTrace& t);
    // A stage event ("B2 for frame 12"), at the newest time.
    void addStageEvent(const std::string& message, const std::string& name, int level);

    // Writes the summary and closes the file; later calls do nothing. Throws McapError.
    void finish();
    McapRecordingStats stats() const;
    const std::filesystem::path& path() const { return path_; }

private:
    void add(const char* topic, std::uint64_t time, const nlohmann::json& message);
    void mountsAt(std::uint64_t time);

    std::filesystem::path path_;
    McapRecordingOptions options_;
    mutable std::mutex mutex_;
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
    std::unique_ptr<McapWriter> writer_;
    std::map<std::string, std::uint16_t> channels_;
    std::map<std::string, std::uint32_t> sequence_;
    McapRecordingStats stats_;
    std::uint64_t now_ = 0;
    bool any_message_ = false, mounts_sent_ = false, have_mounts_ = false;
    Pose3 base_T_lidar_ = Pose3::Identity();
    std::optional<Pose3> base_T_camera_;
    nlohmann::json path_points_ = nlohmann::json::array();
};

}  // namespace sitewalk::core::review
