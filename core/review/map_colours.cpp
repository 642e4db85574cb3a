#include "core/review/map_colours.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgcodecs.hpp>

#include "core/review/record_json.hpp"
#include "core/store/inside_folder.hpp"

namespace sitewalk::core::review {

std::vector<slam::LasColour> mapColours(const InspectionStore& store, const std::vector<Eigen::Vector3f>& points,
                                        const MapColourOptions& options, std::size_t* coloured) {
    if (coloured) *coloured = 0;
    const auto camera = cameraFromSettings(store.info().settings_json);
    if (!camera || points.empty()) return {};
    std::vector<FrameRecord> posed;
    for (const FrameRecord& f : store.frames())
        if (f.pose) posed.push_back(f);
    if (posed.empty()) return {};
    if (options.max_frames > 0 && posed.size() > options.max_frames) {
        std::vector<FrameRecord> kept;
        const double step = static_cast<double>(posed.size()) / static_cast<double>(options.max_frames);
        for (std::size_t i = 0; i < options.max_frames; ++i) kept.push_back(posed[static_cast<std::size_t>(i * step)]);
        posed = std::move(kept);
    }
    std::vector<slam::LasColour> colours(points.size(), slam::LasColour{0, 0, 0});
    std::vector<float> best(points.size(), std::numeric_limits<float>::infinity());
    std::size_t seen = 0;
    for (const FrameRecord& f : posed) {
        const std::filesystem::path file = insideFolder(store.dir(), f.image_path);  // nothing outside the inspection
        if (file.empty()) continue;
        const cv::Mat image = cv::imread(file.string(), cv::IMREAD_COLOR);  // BGR
        if (image.empty()) continue;
        // The stored image may be smaller than the camera's native size: normalised coordinates hold.
        const Pose3 camera_T_map = (*f.pose * camera->base_T_camera).inverse();
        const Eigen::Matrix3f R = camera_T_map.linear().cast<float>();
        const Eigen::Vector3f t = camera_T_map.translation().cast<float>();
        const float max_range = static_cast<float>(options.max_range_m);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const Eigen::Vector3f pc = R * points[i] + t;
            const float d = pc.norm();
            if (!(pc.x() > 0.05f) || d > max_range || d >= best[i]) continue;
            const auto n = camera->project(pc.cast<double>());
            if (!n || n->x() < 0 || n->x() >= 1 || n->y() < 0 || n->y() >= 1) continue;
            const int u = std::min(image.cols - 1, static_cast<int>(n->x() * image.cols));
            const int v = std::min(image.rows - 1, static_cast<int>(n->y() * image.rows));
            const cv::Vec3b bgr = image.at<cv::Vec3b>(v, u);
            if (!std::isfinite(best[i])) ++seen;
            best[i] = d;
            // 8 bits to LAS's 16: 255 becomes 65535.
            colours[i] = {static_cast<std::uint16_t>(bgr[2] * 257), static_cast<std::uint16_t>(bgr[1] * 257),
                          static_cast<std::uint16_t>(bgr[0] * 257)};
        }
    }
    if (coloured) *coloured = seen;
    if (seen == 0) return {};
    return colours;
}

}  // namespace sitewalk::core::review
