#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "ai/video/frame_selector.hpp"

using namespace sitewalk;
using namespace sitewalk::ai::video;

namespace {

// A synthetic view: a few shapes, shifted by `dx` pixels, with a brightness offset.
cv::Mat view(int dx, int brightness = 0, int seed = 1) {
    cv::Mat m(240, 320, CV_8UC3, cv::Scalar(90, 90, 90));
    cv::rectangle(m, {40 + dx, 60}, {120 + dx, 200}, {20, 200, 240}, cv::FILLED);
    cv::circle(m, {220 + dx, 100}, 40 * seed, {200, 40, 40}, cv::FILLED);
    cv::line(m, {0, 220}, {319, 180}, {250, 250, 250}, 6);
    m += cv::Scalar(brightness, brightness, brightness);
    return m;
}

core::EncodedImage encode(const cv::Mat& m, double t) {
    core::EncodedImage img;
    img.stamp = core::Timestamp::fromSeconds(t);
    img.width = m.cols;
    img.height = m.rows;
    cv::imencode(".jpg", m, img.bytes);
    return img;
}

FrameSignature sig(const cv::Mat& m) { return FrameSignature::fromPixels(m.data, m.cols, m.rows, 3, static_cast<int>(m.step)); }

core::Pose3 at(double x, double yaw = 0) {
    core::Pose3 p = core::Pose3::Identity();
    p.translation() = Eigen::Vector3d(x, 0, 0);
    p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return p;
}

}  // namespace

TEST(FrameDifference, is_zero_for_the_same_view_and_large_for_another) {
    EXPECT_NEAR(frameDifference(sig(view(0)), sig(view(0))), 0.0, 1e-9);
    EXPECT_GT(frameDifference(sig(view(0)), sig(view(90, 0, 2))), 0.15);
    EXPECT_EQ(frameDifference(sig(view(0)), FrameSignature{}), 1.0);
}

TEST(FrameDifference, ignores_an_exposure_change_alone) {
    EXPECT_LT(frameDifference(sig(view(0)), sig(view(0, 25))), 0.08);
}

TEST(FrameSignature, decodes_jpeg_and_rejects_garbage) {
    const auto s = FrameSignature::fromEncoded(encode(view(0), 0));
    EXPECT_TRUE(s.valid());
    EXPECT_EQ(s.width, 32);
    EXPECT_EQ(s.height, 24);
    const std::vector<std::uint8_t> junk(100, 0x42);
    EXPECT_FALSE(FrameSignature::fromEncoded(junk.data(), junk.size()).valid());
}

TEST(FrameSelector, skips_a_repeated_view_and_keeps_a_new_one) {
    FrameSelector sel;
    EXPECT_STREQ(sel.offer(encode(view(0), 0.0)).reason, "first");
    const auto dup = sel.offer(encode(view(0), 1.0));
    EXPECT_FALSE(dup.keep);
    EXPECT_STREQ(dup.reason, "duplicate");
    const auto moved = sel.offer(encode(view(80, 0, 2), 2.0));
    EXPECT_TRUE(moved.keep);
    EXPECT_STREQ(moved.reason, "image");
}

TEST(FrameSelector, compares_with_the_last_kept_frame_so_slow_drift_is_caught) {
    FrameSelector sel;
    sel.offer(encode(view(0), 0));
    int kept = 0;
    for (int i = 1; i <= 30; ++i) kept += sel.offer(encode(view(i * 4), i)).keep;
    EXPECT_GE(kept, 1);   // 120 px of drift in 4 px steps is a new view at some point
    EXPECT_LT(kept, 30);  // but not every small step
}

TEST(FrameSelector, keeps_a_similar_looking_frame_after_the_robot_moved_or_turned) {
    FrameSelectorConfig cfg;
    cfg.max_interval_s = 0;
    FrameSelector sel(cfg);
    const auto img = encode(view(0), 0);
    sel.offer(img, at(0));
    EXPECT_FALSE(sel.offer(encode(view(0), 1), at(0.2)).keep);
    const auto walked = sel.offer(encode(view(0), 2), at(1.0));
    EXPECT_TRUE(walked.keep);
    EXPECT_STREQ(walked.reason, "pose");
    const auto turned = sel.offer(encode(view(0), 3), at(1.0, 0.5));
    EXPECT_TRUE(turned.keep);
}

TEST(FrameSelector, keeps_a_frame_when_too_long_has_passed) {
    FrameSelectorConfig cfg;
    cfg.max_interval_s = 5.0;
    FrameSelector sel(cfg);
    sel.offer(encode(view(0), 0));
    EXPECT_FALSE(sel.offer(encode(view(0), 4.0)).keep);
    const auto late = sel.offer(encode(view(0), 5.5));
    EXPECT_TRUE(late.keep);
    EXPECT_STREQ(late.reason, "interval");
}

TEST(FrameSelector, keeps_an_undecodable_frame_so_the_analysis_can_report_it) {
    FrameSelector sel;
    sel.offer(encode(view(0), 0));
    core::EncodedImage broken;
    broken.stamp = core::Timestamp::fromSeconds(1);
    broken.bytes = {1, 2, 3};
    const auto d = sel.offer(broken);
    EXPECT_TRUE(d.keep);
    EXPECT_STREQ(d.reason, "undecodable");
    // The last good view is still the reference.
    EXPECT_FALSE(sel.offer(encode(view(0), 2)).keep);
}
