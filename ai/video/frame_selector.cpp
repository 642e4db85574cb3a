#include "ai/video/frame_selector.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace sitewalk::ai::video {

namespace {

FrameSignature fromMat(const cv::Mat& image, int thumb_size) {
    FrameSignature sig;
    if (image.empty() || thumb_size <= 0) return sig;
    cv::Mat gray;
    if (image.channels() == 3) cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
    else if (image.channels() == 4) cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
    else gray = image;
    // Keep the aspect ratio: thumb_size columns.
    const int w = thumb_size;
    const int h = std::max(1, static_cast<int>(std::lround(static_cast<double>(thumb_size) * gray.rows / gray.cols)));
    cv::Mat small;
    cv::resize(gray, small, cv::Size(w, h), 0, 0, cv::INTER_AREA);
    sig.width = w;
    sig.height = h;
    sig.thumb.assign(small.begin<std::uint8_t>(), small.end<std::uint8_t>());
    return sig;
}

double rotationAngle(const Eigen::Matrix3d& r) {
    const double c = std::clamp((r.trace() - 1.0) / 2.0, -1.0, 1.0);
    return std::acos(c);
}

}  // namespace

FrameSignature FrameSignature::fromEncoded(const std::uint8_t* data, std::size_t size, int thumb_size) {
    if (!data || size == 0) return {};
    const cv::Mat buf(1, static_cast<int>(size), CV_8U, const_cast<std::uint8_t*>(data));
    cv::Mat img;
    try {
        // Reduced decoding is much faster and enough for a 32-pixel thumbnail.
        img = cv::imdecode(buf, cv::IMREAD_REDUCED_GRAYSCALE_4);
        if (img.empty()) img = cv::imdecode(buf, cv::IMREAD_GRAYSCALE);
    } catch (const cv::Exception&) {
        return {};
    }
    return fromMat(img, thumb_size);
}

FrameSignature FrameSignature::fromEncoded(const core::EncodedImage& image, int thumb_size) {
    return fromEncoded(image.bytes.data(), image.bytes.size(), thumb_size);
}

FrameSignature FrameSignature::fromPixels(const std::uint8_t* pixels, int width, int height, int channels,
                                          int stride_bytes, int thumb_size) {
    if (!pixels || width <= 0 || height <= 0 || (channels != 1 && channels != 3 && channels != 4)) return {};
    const cv::Mat m(height, width, CV_8UC(channels), const_cast<std::uint8_t*>(pixels),
                    static_cast<std::size_t>(stride_bytes));
    return fromMat(m, thumb_size);
}

double frameDifference(const FrameSignature& a, const FrameSignature& b) {
    if (!a.valid() || !b.valid()) return 1.0;
    if (a.width != b.width || a.height != b.height) return 1.0;
    const std::size_t n = a.thumb.size();
    double mean_a = 0, mean_b = 0;
    for (std::size_t i = 0; i < n; ++i) {
        mean_a += a.thumb[i];
        mean_b += b.thumb[i];
    }
    mean_a /= static_cast<double>(n);
    mean_b /= static_cast<double>(n);
    // Structure: mean absolute difference once the global brightness offset is removed
    // (auto-exposure changes alone are not a new view).
    double mad = 0;
    for (std::size_t i = 0; i < n; ++i) mad += std::abs((a.thumb[i] - mean_a) - (b.thumb[i] - mean_b));
    mad /= static_cast<double>(n);
    return std::min(1.0, mad / 64.0);
}

FrameSelector::FrameSelector(FrameSelectorConfig config) : config_(config) {}

void FrameSelector::reset() {
    last_sig_ = {};
    last_pose_.reset();
    last_stamp_.reset();
}

SelectionDecision FrameSelector::offer(const FrameSignature& sig, core::Timestamp stamp,
                                       const std::optional<core::Pose3>& pose) {
    SelectionDecision d;
    auto keep = [&](const char* reason) {
        d.keep = true;
        d.reason = reason;
        if (sig.valid()) last_sig_ = sig;
        last_pose_ = pose;
        last_stamp_ = stamp;
        return d;
    };
    if (!sig.valid()) return keep("undecodable");
    if (!last_stamp_ || !last_sig_.valid()) return keep("first");
    d.difference = frameDifference(sig, last_sig_);
    if (d.difference >= config_.min_difference) return keep("image");
    if (pose && last_pose_) {
        const core::Pose3 delta = last_pose_->inverse() * *pose;
        if (delta.translation().norm() >= config_.min_translation_m ||
            rotationAngle(delta.rotation()) >= config_.min_rotation_rad)
            return keep("pose");
    }
    if (config_.max_interval_s > 0 && stamp - *last_stamp_ >= config_.max_interval_s) return keep("interval");
    d.reason = "duplicate";
    return d;
}

SelectionDecision FrameSelector::offer(const core::EncodedImage& image, const std::optional<core::Pose3>& pose) {
    return offer(FrameSignature::fromEncoded(image, config_.thumb_size), image.stamp, pose);
}

}  // namespace sitewalk::ai::video
