// The fake server's crude hazard detector: large saturated regions (the unit tests'
// synthetic frames) and the small cues of the simulator's scenes (standing water, bricks),
// without calling a look-alike or a plain site a hazard.
#include <gtest/gtest.h>

#include <QByteArray>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "tests/ai/fake_ollama/fake_replies.hpp"

using sitewalk::test::hazardInImage;

namespace {

// A grey site at 640x360 (floor below, wall above) with some grey texture.
cv::Mat site() {
    cv::Mat img(360, 640, CV_8UC3, cv::Scalar(112, 118, 117));
    img(cv::Rect(0, 0, 640, 150)).setTo(cv::Scalar(128, 136, 136));
    for (int i = 0; i < 30; ++i)
        cv::rectangle(img, cv::Rect((i * 71) % 600, (i * 37) % 320, 20, 20), cv::Scalar(90 + i, 92 + i, 95 + i), cv::FILLED);
    return img;
}

std::string base64(const cv::Mat& img) {
    std::vector<std::uint8_t> jpg;
    cv::imencode(".jpg", img, jpg, {cv::IMWRITE_JPEG_QUALITY, 88});
    return QByteArray(reinterpret_cast<const char*>(jpg.data()), static_cast<int>(jpg.size())).toBase64().toStdString();
}

std::string category(const cv::Mat& img) {
    const auto h = hazardInImage(base64(img));
    return h ? h->hazard.category : "none";
}

// An ellipse covering about `fraction` of the frame, centred at (x, y).
void blob(cv::Mat& img, int x, int y, double fraction, const cv::Scalar& bgr) {
    const double area = fraction * img.cols * img.rows;
    const int a = static_cast<int>(std::sqrt(area * 3 / CV_PI)), b = std::max(1, a / 3);
    cv::ellipse(img, {x, y}, {a, b}, 0, 0, 360, bgr, cv::FILLED);
}

const cv::Scalar kPuddle(91, 70, 49);   // the simulator's puddle on the floor (BGR)
const cv::Scalar kJug(126, 55, 18);     // the saturated blue water container (a look-alike)
const cv::Scalar kBrick(21, 30, 93);    // brick red in the scene's light

}  // namespace

TEST(FakeHazardDetector, a_plain_site_shows_no_hazard) { EXPECT_EQ(category(site()), "none"); }

TEST(FakeHazardDetector, a_small_puddle_on_the_floor_reads_as_a_cord_in_water) {
    cv::Mat img = site();
    blob(img, 330, 270, 0.01, kPuddle);
    EXPECT_EQ(category(img), "electrical");
}

TEST(FakeHazardDetector, the_same_colour_above_the_horizon_or_too_small_is_not_water) {
    cv::Mat high = site();
    blob(high, 330, 60, 0.01, kPuddle);
    EXPECT_EQ(category(high), "none");
    cv::Mat tiny = site();
    blob(tiny, 330, 270, 0.001, kPuddle);
    EXPECT_EQ(category(tiny), "none");
}

TEST(FakeHazardDetector, a_small_saturated_blue_jug_is_not_water) {
    cv::Mat img = site();
    blob(img, 500, 250, 0.012, kJug);
    EXPECT_EQ(category(img), "none");
}

TEST(FakeHazardDetector, brick_red_on_the_floor_reads_as_debris) {
    cv::Mat img = site();
    blob(img, 200, 250, 0.006, kBrick);
    EXPECT_EQ(category(img), "housekeeping");
}

TEST(FakeHazardDetector, bricks_stacked_high_or_raised_read_as_a_load_that_can_strike) {
    cv::Mat stack = site(), raised = site();
    cv::rectangle(stack, cv::Rect(300, 180, 24, 60), kBrick, cv::FILLED);   // a tall pile on the floor
    cv::rectangle(raised, cv::Rect(300, 40, 60, 20), kBrick, cv::FILLED);   // up on the forks
    EXPECT_EQ(category(stack), "struck_by");
    EXPECT_EQ(category(raised), "struck_by");
}

// Scene B's forklift holds its bricks up in the shade of the mast (value ~62) while a bigger
// pile lies on the floor: the raised load is the worse hazard and is the one reported.
TEST(FakeHazardDetector, a_raised_load_in_the_shade_is_reported_before_a_bigger_pile) {
    cv::Mat img = site();
    const cv::Scalar shaded_brick(14, 20, 63);
    cv::rectangle(img, cv::Rect(420, 90, 50, 25), shaded_brick, cv::FILLED);  // up on the forks
    cv::rectangle(img, cv::Rect(100, 260, 120, 25), kBrick, cv::FILLED);      // flat pile, larger
    const auto h = hazardInImage(base64(img));
    ASSERT_TRUE(h.has_value());
    EXPECT_EQ(h->hazard.category, "struck_by");
    EXPECT_NEAR(h->box[0], 420.0 / img.cols, 0.03);
    EXPECT_NEAR(h->box[3], 115.0 / img.rows, 0.03);
    cv::Mat pile_only = site();
    cv::rectangle(pile_only, cv::Rect(100, 260, 120, 25), kBrick, cv::FILLED);
    EXPECT_EQ(category(pile_only), "housekeeping");
}

TEST(FakeHazardDetector, the_box_surrounds_the_pixels_that_gave_the_hazard_away) {
    cv::Mat img = site();
    cv::rectangle(img, cv::Rect(160, 120, 320, 120), cv::Scalar(20, 210, 230), cv::FILLED);  // yellow
    const auto h = hazardInImage(base64(img));
    ASSERT_TRUE(h.has_value());
    EXPECT_NEAR(h->box[0], 160.0 / img.cols, 0.03);
    EXPECT_NEAR(h->box[1], 120.0 / img.rows, 0.03);
    EXPECT_NEAR(h->box[2], 480.0 / img.cols, 0.03);
    EXPECT_NEAR(h->box[3], 240.0 / img.rows, 0.03);
    cv::Mat puddle = site();
    blob(puddle, 330, 270, 0.01, kPuddle);
    const auto w = hazardInImage(base64(puddle));
    ASSERT_TRUE(w.has_value());
    EXPECT_LT(w->box[0], 330.0 / img.cols);
    EXPECT_GT(w->box[2], 330.0 / img.cols);
    EXPECT_LT(w->box[1], 270.0 / img.rows);
    EXPECT_GT(w->box[3], 270.0 / img.rows);
    EXPECT_LT(w->box[2] - w->box[0], 0.3);
}

TEST(FakeHazardDetector, a_large_saturated_region_decides_by_its_hue) {
    cv::Mat yellow = site(), red = site(), blue = site();
    cv::rectangle(yellow, cv::Rect(200, 100, 200, 150), cv::Scalar(20, 210, 230), cv::FILLED);
    cv::rectangle(red, cv::Rect(200, 100, 200, 150), cv::Scalar(20, 40, 220), cv::FILLED);
    cv::rectangle(blue, cv::Rect(200, 100, 200, 150), cv::Scalar(220, 80, 20), cv::FILLED);
    EXPECT_EQ(category(yellow), "falls");
    EXPECT_EQ(category(red), "housekeeping");
    EXPECT_EQ(category(blue), "electrical");
}

TEST(FakeHazardDetector, what_is_no_image_shows_nothing) { EXPECT_FALSE(hazardInImage("bm90IGFuIGltYWdl").has_value()); }

TEST(FakeReport, the_corrective_action_fits_the_clause_the_hazard_cites) {
    using sitewalk::test::recommendationFor;
    EXPECT_NE(recommendationFor({"1926.405(a)(2)"}, "electrical").find("GFCI"), std::string::npos);
    EXPECT_NE(recommendationFor({"1926.1053(b)(6)"}, "falls").find("tie it off"), std::string::npos);
    EXPECT_NE(recommendationFor({"SITE-4(b)"}, "housekeeping").find("site policy SITE-4(b)"), std::string::npos);
    // The first clause with words decides; with none, the category does.
    EXPECT_EQ(recommendationFor({"1926.9999(a)", "1926.25(a)"}, "falls"), recommendationFor({"1926.25(a)"}, "other"));
    EXPECT_NE(recommendationFor({}, "ppe"), recommendationFor({}, "falls"));
}

TEST(FakeReport, a_title_says_what_the_hazard_is_and_where) {
    using sitewalk::test::titleFor;
    EXPECT_EQ(titleFor({"1926.405(a)(2)"}, "electrical", "13.2 m ahead and 5.6 m to the left of the start (within 0.2 m)"),
              "Extension cord in standing water, 13.2 m ahead and 5.6 m to the left of the start");
    EXPECT_EQ(titleFor({"SITE-4(a)"}, "electrical", "not placed on the map"), "Electrical hazard");
}
