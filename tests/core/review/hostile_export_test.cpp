// Exports of an inspection that came from someone else (issue 21): whatever its poses, text
// and images hold, an export ends quickly, stays bounded and shows the text as text.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cmath>
#include <limits>
#include <regex>

#include "core/review/helvetica_metrics.hpp"
#include "core/review/jpeg_info.hpp"
#include "core/review/map_plan.hpp"
#include "core/review/report_exporters.hpp"
#include "core/review/text_codec.hpp"
#include "review_fixture.hpp"

using namespace sitewalk::core;
using namespace sitewalk::core::review;
using namespace sitewalk::core::review::test;

namespace {

std::size_t count(const std::string& haystack, const std::string& needle) {
    std::size_t n = 0;
    for (auto at = haystack.find(needle); at != std::string::npos; at = haystack.find(needle, at + 1)) ++n;
    return n;
}

// The PDF's text strings in drawing order, joined by spaces (the writer does not compress).
std::string pdfStrings(const std::string& pdf) {
    static const std::regex tj(R"(\(((?:[^()\\]|\\.)*)\) Tj)");
    std::string out;
    for (std::sregex_iterator it(pdf.begin(), pdf.end(), tj), end; it != end; ++it) out += (*it)[1].str() + " ";
    return out;
}

void setX(InspectionSnapshot& snap, std::size_t frame, double x) {
    Pose3 p = Pose3::Identity();
    p.translation() = Eigen::Vector3d(x, 0.5, 0.3);
    snap.frames.at(frame).frame.pose = p;
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

// A pose 1e12 m away drew one grid line every 5000 km: 200 000 lines per axis in each map.
TEST(HostileExport, a_far_pose_leaves_the_map_with_a_note_and_few_grid_lines) {
    TempDir dir("far-pose");
    auto s = makeSample(dir.path());
    auto snap = loadSnapshot(*s.store);
    setX(snap, 2, 1e12);
    const auto html = exportHtml(snap);
    EXPECT_LE(count(html, "<line "), 4 * 2u * MapPlan::kMaxGridLines);  // the plan and 3 findings' insets
    EXPECT_NE(html.find("1 frame has a position more than 10000 km from the map origin, or not a number, and is "
                        "left off the map."),
              std::string::npos);
    EXPECT_NE(html.find("<svg class=\"map\""), std::string::npos) << "the other frames are still drawn";
    const auto pdf = exportPdf(snap);
    EXPECT_LT(count(pdf, " l S\n"), 1000u);
    EXPECT_NE(pdfStrings(pdf).find("10000 km from the map origin"), std::string::npos);
}

// At |x| >= 2^53 the grid step no longer moved x: the export looped for ever.
TEST(HostileExport, huge_and_non_finite_poses_do_not_hang_the_export) {
    TempDir dir("huge-pose");
    auto s = makeSample(dir.path());
    auto snap = loadSnapshot(*s.store);
    setX(snap, 1, 1e16);
    setX(snap, 2, -1e300);
    setX(snap, 3, std::numeric_limits<double>::infinity());
    setX(snap, 4, std::numeric_limits<double>::quiet_NaN());
    const auto t0 = std::chrono::steady_clock::now();
    const auto html = exportHtml(snap);
    const auto pdf = exportPdf(snap);
    EXPECT_LT(secondsSince(t0), 10.0);
    EXPECT_LE(count(html, "<line "), 4 * 2u * MapPlan::kMaxGridLines);  // the plan and 3 findings' insets
    EXPECT_NE(html.find("4 frames have a position more than 10000 km"), std::string::npos);
    EXPECT_NE(pdfStrings(pdf).find("4 frames have a position"), std::string::npos);
    // The frame tables still give the position as it was stored, in powers of ten when it is long.
    EXPECT_NE(html.find("-1.000e+300"), std::string::npos);
}

TEST(HostileExport, a_walk_of_any_extent_gets_a_bounded_grid) {
    for (double far : {0.0, 3.0, 1234.5, 9.9e6}) {
        std::vector<FrameRecord> frames(2);
        frames[0].id = 1;
        frames[1].id = 2;
        for (auto& f : frames) f.pose = Pose3::Identity();
        frames[1].pose->translation() = Eigen::Vector3d(far, -far, 0);
        const MapPlan plan(frames);
        EXPECT_EQ(plan.leftOff(), 0u);
        for (bool x_axis : {true, false}) {
            const auto lines = plan.gridLines(x_axis);
            EXPECT_GE(lines.size(), 1u) << far;
            EXPECT_LE(lines.size(), 12u) << far;
            for (double v : lines) {
                EXPECT_GE(v, x_axis ? plan.minCorner().x : plan.minCorner().y);
                EXPECT_LE(v, x_axis ? plan.maxCorner().x : plan.maxCorner().y);
            }
        }
    }
}

// Each piece of a word too long for its line measured the rest again: a 3.2 MB word took 53 s.
TEST(HostileExport, a_long_unbroken_word_wraps_in_linear_time) {
    std::string word;
    for (std::size_t i = 0; word.size() < 3'200'000; ++i) word += static_cast<char>('a' + i % 26);
    const auto t0 = std::chrono::steady_clock::now();
    const auto lines = wrapText(word, PdfFont::Helvetica, 9.5, 495);
    EXPECT_LT(secondsSince(t0), 5.0);
    ASSERT_GT(lines.size(), 1000u);
    std::string joined;
    for (const auto& l : lines) {
        ASSERT_LE(textWidth(l, PdfFont::Helvetica, 9.5), 495.0 + 1e-9) << l;
        joined += l;
    }
    EXPECT_EQ(joined, word);
}

TEST(HostileExport, a_pdf_of_a_finding_with_a_3_mb_word_is_written_in_seconds) {
    TempDir dir("long-word");
    auto s = makeSample(dir.path());
    auto snap = loadSnapshot(*s.store);
    snap.findings.at(0).text = std::string(3'200'000, 'W');
    const auto t0 = std::chrono::steady_clock::now();
    const auto pdf = exportPdf(snap);
    EXPECT_LT(secondsSince(t0), 10.0);
    EXPECT_NE(pdfStrings(pdf).find(std::string(50, 'W')), std::string::npos);
}

TEST(HostileExport, bidi_overrides_and_control_characters_never_reach_a_report) {
    TempDir dir("controls");
    auto s = makeSample(dir.path());
    auto snap = loadSnapshot(*s.store);
    const std::string rlo = "\xE2\x80\xAE";
    snap.findings.at(0).title = "Ladder " + rlo + "txt.exe\x1b]0;owned\x07";
    snap.findings.at(0).corrective_action = "Call \xE2\x81\xA6+1 555\xE2\x81\xA9 \xC2\x9B" "2J";
    snap.info.site = "Site\x08\x08\x08\x08Other site";
    for (const auto& [name, text] : {std::pair{"html", exportHtml(snap)}, std::pair{"md", exportMarkdown(snap)},
                                     std::pair{"csv", exportCsv(snap)}}) {
        for (const std::string& bad : {rlo, std::string("\x1b"), std::string("\x07"), std::string("\x08"),
                                       std::string("\xE2\x81\xA6"), std::string("\xC2\x9B")})
            EXPECT_EQ(text.find(bad), std::string::npos) << name;
        EXPECT_NE(text.find("Ladder \xEF\xBF\xBDtxt.exe"), std::string::npos) << name;
    }
}

// A JPEG whose header claims 65535 x 65535 was embedded as it was: 4.3 gigapixels for the
// PDF reader (or the browser) to decode.
TEST(HostileExport, a_jpeg_claiming_a_huge_size_is_not_embedded_and_the_report_says_so) {
    TempDir dir("huge-jpeg");
    auto s = makeSample(dir.path());
    auto snap = loadSnapshot(*s.store);
    auto bytes = makeJpeg(32, 24, 1);
    bool patched = false;
    for (std::size_t i = 2; i + 9 < bytes.size() && !patched; ++i) {
        if (bytes[i] == 0xFF && bytes[i + 1] == 0xC0) {  // SOF0: length, bits, height, width
            bytes[i + 5] = bytes[i + 6] = bytes[i + 7] = bytes[i + 8] = 0xFF;
            patched = true;
        }
    }
    ASSERT_TRUE(patched);
    const auto info = readJpegInfo(bytes);
    ASSERT_TRUE(info);
    ASSERT_EQ(info->width, 65535);
    const auto& frame = snap.frames.at(1).frame;  // the first finding's first frame
    {
        std::FILE* f = std::fopen((snap.dir / frame.image_path).c_str(), "wb");
        ASSERT_TRUE(f);
        std::fwrite(bytes.data(), 1, bytes.size(), f);
        std::fclose(f);
    }
    const auto pdf = exportPdf(snap);
    EXPECT_EQ(pdf.find("/Width 65535"), std::string::npos);
    EXPECT_NE(pdf.find("/Width 160 /Height 120"), std::string::npos) << "the other frames are embedded";
    EXPECT_NE(pdfStrings(pdf).find("image too large to show: 65535 x 65535 pixels"), std::string::npos);
    const auto html = exportHtml(snap);
    EXPECT_NE(html.find("Image too large to show: 65535 x 65535 pixels."), std::string::npos);
    EXPECT_EQ(html.find(base64Encode(bytes)), std::string::npos);
    EXPECT_NE(html.find("src=\"data:image/jpeg;base64,/9j/"), std::string::npos);
}

TEST(HostileExport, frames_up_to_8k_video_are_embedded) {
    EXPECT_FALSE(tooLargeToEmbed({7680, 4320, 3, 8, false}));
    EXPECT_FALSE(tooLargeToEmbed({1920, 1080, 3, 8, false}));
    EXPECT_TRUE(tooLargeToEmbed({8193, 10, 3, 8, false}));
    EXPECT_TRUE(tooLargeToEmbed({7000, 7000, 3, 8, false}));
    EXPECT_TRUE(tooLargeToEmbed({65535, 65535, 3, 8, false}));
    // A 12-bit JPEG is no /DCTDecode image either (PDF readers decode 8 bits per component).
    auto bytes = makeJpeg(32, 24, 1);
    ASSERT_TRUE(readJpegInfo(bytes));
    for (std::size_t i = 2; i + 4 < bytes.size(); ++i)
        if (bytes[i] == 0xFF && bytes[i + 1] == 0xC0) {
            bytes[i + 4] = 12;
            break;
        }
    EXPECT_FALSE(readJpegInfo(bytes));
}
