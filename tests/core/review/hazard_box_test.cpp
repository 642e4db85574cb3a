// B3's box of the hazard on the report photos: which frames get one (the rule the console
// shares), where the PDF strokes it over the embedded JPEG, and the HTML overlay.
#include <gtest/gtest.h>

#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <sstream>

#include "core/review/hazard_box.hpp"
#include "core/review/pdf_writer.hpp"
#include "core/review/report_exporters.hpp"
#include "review_fixture.hpp"

using namespace sitewalk::core;
using namespace sitewalk::core::review;
using namespace sitewalk::core::review::test;

namespace {

const ImageBox kLadderBox{0.25, 0.10, 0.60, 0.80};   // frame 1: unsafe, falls
const ImageBox kHelmetBox{0.55, 0.02, 0.95, 0.40};   // frame 3: held for review, PPE

FrameTrace traceWith(AssessmentStatus status, std::optional<SafetyLabel> label, std::optional<ImageBox> box) {
    FrameTrace t;
    AssessmentRecord a;
    a.status = status;
    a.label = label;
    a.severity = 4;
    a.category = HazardCategory::Electrical;
    a.box = box;
    t.assessment = a;
    return t;
}

// The sample inspection with boxes on frame 1 (the ladder finding's first photo, unsafe)
// and frame 3 (the PPE finding's photo, held for review); frame 2 keeps no box.
Sample boxedSample(const std::filesystem::path& dir) {
    auto s = makeSample(dir);
    auto a = *s.store->latestAssessment(s.frames[1]);
    a.id = 0;
    a.category = HazardCategory::Falls;
    a.box = kLadderBox;
    s.store->addAssessment(a);
    a = *s.store->latestAssessment(s.frames[3]);
    a.id = 0;
    a.status = AssessmentStatus::Held;
    a.category = HazardCategory::Ppe;
    a.box = kHelmetBox;
    s.store->addAssessment(a);
    return s;
}

// The page content streams of a PDF written by PdfWriter (uncompressed, "<< /Length n >>").
std::vector<std::string> contentStreams(const std::string& pdf) {
    std::vector<std::string> out;
    const std::regex head(R"(<< /Length (\d+) >>\nstream\n)");
    for (auto it = std::sregex_iterator(pdf.begin(), pdf.end(), head); it != std::sregex_iterator(); ++it) {
        const auto start = static_cast<std::size_t>(it->position(0) + it->length(0));
        out.push_back(pdf.substr(start, std::stoul((*it)[1].str())));
    }
    return out;
}

std::vector<std::string> lines(const std::string& s) {
    std::vector<std::string> out;
    std::istringstream in(s);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

std::vector<double> numbers(const std::string& line) {
    std::vector<double> out;
    std::istringstream in(line);
    for (std::string tok; in >> tok;) {
        char* end = nullptr;
        const double v = std::strtod(tok.c_str(), &end);
        if (end && *end == '\0') out.push_back(v);
    }
    return out;
}

struct Placed {
    int page = 0;
    std::size_t line = 0;
    double x = 0, y = 0, w = 0, h = 0;  // where the image is drawn, points
};

// Every "q w 0 0 h x y cm /ImN Do Q" in page order.
std::vector<Placed> imagePlacements(const std::vector<std::string>& pages) {
    std::vector<Placed> out;
    const std::regex draw(R"(^q (\S+) 0 0 (\S+) (\S+) (\S+) cm /Im\d+ Do Q$)");
    for (std::size_t p = 0; p < pages.size(); ++p) {
        const auto ls = lines(pages[p]);
        for (std::size_t i = 0; i < ls.size(); ++i) {
            std::smatch m;
            if (std::regex_match(ls[i], m, draw))
                out.push_back({static_cast<int>(p), i, std::stod(m[3]), std::stod(m[4]), std::stod(m[1]), std::stod(m[2])});
        }
    }
    return out;
}

int run(const std::string& cmd) { return std::system((cmd + " 2>&1").c_str()); }

}  // namespace

TEST(HazardBox, is_drawn_while_the_verdict_that_counts_says_hazard) {
    const ImageBox b{0.1, 0.2, 0.3, 0.4};
    auto unsafe = hazardBox(traceWith(AssessmentStatus::Ok, SafetyLabel::Unsafe, b));
    ASSERT_TRUE(unsafe);
    EXPECT_EQ(unsafe->tone, BoxTone::Unsafe);
    EXPECT_DOUBLE_EQ(unsafe->box.x0, 0.1);
    EXPECT_EQ(boxLabel(*unsafe), "Electrical");
    auto held = hazardBox(traceWith(AssessmentStatus::Held, SafetyLabel::Unsafe, b));
    ASSERT_TRUE(held);
    EXPECT_EQ(held->tone, BoxTone::Held);
    EXPECT_EQ(boxLabel(*held), "Electrical, held for review");

    EXPECT_FALSE(hazardBox(traceWith(AssessmentStatus::Ok, SafetyLabel::Safe, b))) << "a safe frame";
    EXPECT_FALSE(hazardBox(traceWith(AssessmentStatus::Failed, std::nullopt, b))) << "a failed assessment";
    EXPECT_FALSE(hazardBox(traceWith(AssessmentStatus::Ok, SafetyLabel::Unsafe, std::nullopt))) << "no box";
    EXPECT_FALSE(hazardBox(FrameTrace{})) << "not analysed";

    // The inspector's word counts: "safe" takes the box away, "unsafe" confirms a held one.
    auto t = traceWith(AssessmentStatus::Held, SafetyLabel::Unsafe, b);
    t.override_ = FrameOverride{0, SafetyLabel::Safe, "a shadow", "ana", {}};
    EXPECT_FALSE(hazardBox(t));
    t.override_->label = SafetyLabel::Unsafe;
    ASSERT_TRUE(hazardBox(t));
    EXPECT_EQ(hazardBox(t)->tone, BoxTone::Unsafe);

    EXPECT_EQ(boxLegend(true, false), "Red box: where the assessment saw the hazard in the frame.");
    EXPECT_EQ(boxLegend(false, true), "Amber box: a hazard the assessment saw, held for the inspector's review.");
    EXPECT_NE(boxLegend(true, true).find("frame. Amber box"), std::string::npos);

    auto nameless = *unsafe;
    nameless.category.reset();
    EXPECT_EQ(boxLabel(nameless), "Hazard");
}

TEST(PdfReport, strokes_the_box_over_the_photo_where_the_assessment_saw_the_hazard) {
    TempDir dir("pdfbox");
    auto s = boxedSample(dir.path());
    const std::string pdf = exportPdf(loadSnapshot(*s.store));
    const auto pages = contentStreams(pdf);
    ASSERT_GE(pages.size(), 4u);
    // The findings' photos in report order: frames 1 and 2 (ladder), 3 (PPE), 5 (housekeeping).
    const auto placed = imagePlacements(pages);
    ASSERT_EQ(placed.size(), 4u);

    const auto expectBox = [&](const Placed& img, const ImageBox& b, BoxTone tone, const std::string& label) {
        const auto ls = lines(pages[static_cast<std::size_t>(img.page)]);
        ASSERT_GT(ls.size(), img.line + 5);
        // Right after the photo: the stroke colour, the line width, the stroked rectangle.
        const auto c = boxColour(tone);
        const auto rgb = numbers(ls[img.line + 1]);
        ASSERT_EQ(ls[img.line + 1].substr(ls[img.line + 1].size() - 2), "RG") << ls[img.line + 1];
        ASSERT_EQ(rgb.size(), 3u);
        EXPECT_NEAR(rgb[0], c.r / 255.0, 1e-3);
        EXPECT_NEAR(rgb[1], c.g / 255.0, 1e-3);
        EXPECT_NEAR(rgb[2], c.b / 255.0, 1e-3);
        const std::string& re = ls[img.line + 3];
        ASSERT_EQ(re.substr(re.size() - 4), "re S") << re;
        const auto r = numbers(re);
        ASSERT_EQ(r.size(), 4u);
        // PDF's y goes up: the box's bottom (y1) is its lowest point on the page.
        EXPECT_NEAR(r[0], img.x + b.x0 * img.w, 2e-3);
        EXPECT_NEAR(r[1], img.y + (1 - b.y1) * img.h, 2e-3);
        EXPECT_NEAR(r[2], b.width() * img.w, 2e-3);
        EXPECT_NEAR(r[3], b.height() * img.h, 2e-3);
        // Its label, in the photo.
        bool labelled = false;
        for (std::size_t i = img.line + 4; i < img.line + 10 && i < ls.size(); ++i)
            labelled = labelled || ls[i].find("(" + label + ") Tj") != std::string::npos;
        EXPECT_TRUE(labelled) << label;
    };
    expectBox(placed[0], kLadderBox, BoxTone::Unsafe, "Falls");
    expectBox(placed[2], kHelmetBox, BoxTone::Held, "PPE, held for review");
    // Frames 2 and 5 have no box: the photo is followed by its caption.
    for (const auto* img : {&placed[1], &placed[3]}) {
        const auto ls = lines(pages[static_cast<std::size_t>(img->page)]);
        EXPECT_EQ(ls[img->line + 1], "0 0 0 rg") << ls[img->line + 1];
        EXPECT_NE(ls[img->line + 2].find("(Frame "), std::string::npos) << ls[img->line + 2];
    }
    // A legend under each finding's photos says what the colours shown mean.
    std::string all;
    for (const auto& p : pages) all += p;
    const auto count = [&](const std::string& what) {
        std::size_t n = 0;
        for (auto at = all.find(what); at != std::string::npos; at = all.find(what, at + 1)) ++n;
        return n;
    };
    EXPECT_EQ(count("(Red box: where the assessment saw the hazard in the frame.) Tj"), 1u);
    EXPECT_EQ(count("(Amber box: a hazard the assessment saw, held for the inspector's review.) Tj"), 1u);

    // Rendered, the box's left edge is red where the rectangle says and the photo's middle is not.
    ASSERT_EQ(run("pdftoppm -v > /dev/null"), 0) << "needs poppler-utils (scripts/packages.txt)";
    const auto pdf_path = dir / "boxes.pdf";
    {
        std::FILE* f = std::fopen(pdf_path.c_str(), "wb");
        ASSERT_TRUE(f);
        std::fwrite(pdf.data(), 1, pdf.size(), f);
        std::fclose(f);
    }
    if (const char* keep = std::getenv("SITEWALK_REVIEW_KEEP")) std::filesystem::copy_file(
        pdf_path, std::filesystem::path(keep) / "boxes.pdf", std::filesystem::copy_options::overwrite_existing);
    const int page = placed[0].page + 1;
    const double dpi = 288;
    ASSERT_EQ(run("pdftoppm -r 288 -png -f " + std::to_string(page) + " -l " + std::to_string(page) + " -singlefile '" +
                  pdf_path.string() + "' '" + (dir / "page").string() + "' > /dev/null"), 0);
    const cv::Mat png = cv::imread((dir / "page.png").string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(png.empty());
    const auto px = [&](double x_pt, double y_pt) {
        const int col = static_cast<int>(x_pt * dpi / 72), row = static_cast<int>((PdfWriter::kA4Height - y_pt) * dpi / 72);
        return png.at<cv::Vec3b>(row, col);  // BGR
    };
    const auto& img = placed[0];
    const double left = img.x + kLadderBox.x0 * img.w, mid_y = img.y + (1 - (kLadderBox.y0 + kLadderBox.y1) / 2) * img.h;
    const auto edge = px(left, mid_y);
    EXPECT_GT(edge[2], 200);
    EXPECT_LT(edge[1], 60);
    EXPECT_LT(edge[0], 60);
    const auto inside = px(left + 0.1 * img.w, mid_y);
    EXPECT_FALSE(inside[2] > 200 && inside[1] < 60 && inside[0] < 60) << "the box is an outline, the photo shows through";
}

TEST(HtmlExport, lays_the_box_over_the_photo_in_percentages_of_it) {
    TempDir dir("htmlbox");
    auto s = boxedSample(dir.path());
    const std::string html = exportHtml(loadSnapshot(*s.store));
    if (const char* keep = std::getenv("SITEWALK_REVIEW_KEEP")) {
        std::FILE* f = std::fopen((std::filesystem::path(keep) / "boxes.html").c_str(), "wb");
        ASSERT_TRUE(f);
        std::fwrite(html.data(), 1, html.size(), f);
        std::fclose(f);
    }
    EXPECT_NE(html.find("<div class=\"box unsafe\" style=\"left:25.00%;top:10.00%;width:35.00%;height:70.00%\" "
                        "title=\"Falls\"><span>Falls</span></div>"),
              std::string::npos);
    // Near the photo's top: the label goes inside the box; right of the middle: it keeps right.
    EXPECT_NE(html.find("<div class=\"box held top right\" style=\"left:55.00%;top:2.00%;width:40.00%;height:38.00%\" "
                        "title=\"PPE, held for review\"><span>PPE, held for review</span></div>"),
              std::string::npos);
    std::size_t boxes = 0;
    for (auto at = html.find("<div class=\"box "); at != std::string::npos; at = html.find("<div class=\"box ", at + 1)) ++boxes;
    EXPECT_EQ(boxes, 2u) << "frames 2 and 5 have none";
    // Each box sits in the photo's holder, right after its image.
    const std::regex shot("<div class=\"shot\"><img alt=\"Frame 1\" src=\"data:image/jpeg;base64,[A-Za-z0-9+/=]+\">"
                          "<div class=\"box unsafe\"");
    EXPECT_TRUE(std::regex_search(html, shot));
    EXPECT_NE(html.find(".shot{position:relative"), std::string::npos);
    EXPECT_NE(html.find(".box{position:absolute"), std::string::npos);
    // In the colours the PDF and the console use.
    EXPECT_NE(html.find(".box.unsafe{border-color:#e61919}.box.unsafe span{background:#e61919;color:#ffffff}"),
              std::string::npos);
    EXPECT_NE(html.find(".box.held{border-color:#ffb000}.box.held span{background:#ffb000;color:#000000}"),
              std::string::npos);
    EXPECT_NE(html.find("<p class=\"legend\">Red box: where the assessment saw the hazard in the frame.</p>"),
              std::string::npos);
    EXPECT_NE(html.find("<p class=\"legend\">Amber box: a hazard the assessment saw, held for the inspector&#39;s review.</p>"),
              std::string::npos);
}
