// The PDF report checked the way a reader sees it: rendered with pdftoppm and read back
// with pdftotext (poppler-utils).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <regex>

#include "core/review/exporter.hpp"
#include "core/review/json_export.hpp"
#include "core/review/report_exporters.hpp"
#include "core/review/report_text.hpp"
#include "core/review/review_session.hpp"
#include "review_fixture.hpp"

using namespace sitewalk::core;
using namespace sitewalk::core::review;
using namespace sitewalk::core::review::test;

namespace {

int run(const std::string& cmd) { return std::system((cmd + " 2>&1").c_str()); }

bool havePoppler() { return run("pdftotext -v > /dev/null") == 0 && run("pdftoppm -v > /dev/null") == 0; }

std::string pdfText(const std::filesystem::path& pdf) {
    const auto txt = pdf.string() + ".txt";
    if (run("pdftotext -enc UTF-8 '" + pdf.string() + "' '" + txt + "'") != 0) return {};
    return readFile(txt);
}

// pdftotext breaks lines where the layout wrapped them; compare with spaces folded.
std::string folded(std::string s) {
    s = std::regex_replace(s, std::regex("\\s+"), " ");
    return s;
}

void writeFile(const std::filesystem::path& p, const std::string& bytes) {
    std::FILE* f = std::fopen(p.c_str(), "wb");
    ASSERT_TRUE(f);
    std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
}

int pageCount(const std::filesystem::path& pdf) {
    const auto info = pdf.string() + ".info";
    if (run("pdfinfo '" + pdf.string() + "' > '" + info + "'") != 0) return 0;
    std::smatch m;
    const std::string text = readFile(info);
    return std::regex_search(text, m, std::regex("Pages:\\s+(\\d+)")) ? std::stoi(m[1]) : 0;
}

std::string pageText(const std::filesystem::path& pdf, int page) {
    const auto txt = pdf.string() + "." + std::to_string(page) + ".txt";
    const std::string n = std::to_string(page);
    if (run("pdftotext -enc UTF-8 -f " + n + " -l " + n + " '" + pdf.string() + "' '" + txt + "'") != 0) return {};
    return folded(readFile(txt));
}

// Page `page` (1-based) rendered at `dpi`, as the reader's screen shows it.
cv::Mat pageImage(const std::filesystem::path& pdf, int page, int dpi = 50) {
    const auto prefix = pdf.string() + ".p" + std::to_string(page);
    const std::string n = std::to_string(page);
    if (run("pdftoppm -r " + std::to_string(dpi) + " -f " + n + " -l " + n + " -singlefile -png '" + pdf.string() + "' '" +
            prefix + "'") != 0)
        return {};
    return cv::imread(prefix + ".png", cv::IMREAD_COLOR);
}

// Pixels within `tol` of the colour (r, g, b).
int pixelsNear(const cv::Mat& img, int r, int g, int b, int tol) {
    int n = 0;
    for (int y = 0; y < img.rows; ++y)
        for (int x = 0; x < img.cols; ++x) {
            const auto p = img.at<cv::Vec3b>(y, x);
            n += std::abs(p[2] - r) <= tol && std::abs(p[1] - g) <= tol && std::abs(p[0] - b) <= tol;
        }
    return n;
}

// The PDF's objects by number (our writer puts each at "n 0 obj" ... "endobj").
std::map<int, std::string> pdfObjects(const std::string& pdf) {
    std::map<int, std::string> out;
    std::size_t at = 0;
    while ((at = pdf.find(" 0 obj\n", at)) != std::string::npos) {
        std::size_t begin = pdf.rfind('\n', at);
        begin = begin == std::string::npos ? 0 : begin + 1;
        const std::size_t end = pdf.find("endobj", at);
        if (end == std::string::npos) break;
        const std::string num = pdf.substr(begin, at - begin);
        if (!num.empty() && num.find_first_not_of("0123456789") == std::string::npos)
            out[std::stoi(num)] = pdf.substr(at + 7, end - at - 7);
        at = end;
    }
    return out;
}

// The object number after `key` ("/First 12 0 R"), or -1.
int refAfter(const std::string& obj, const std::string& key) {
    std::smatch m;
    return std::regex_search(obj, m, std::regex(key + " (\\d+) 0 R")) ? std::stoi(m[1]) : -1;
}

std::string titleOf(const std::string& obj) {
    std::smatch m;
    return std::regex_search(obj, m, std::regex("/Title \\(((?:[^\\\\)]|\\\\.)*)\\)")) ? std::string(m[1]) : std::string();
}

}  // namespace

TEST(PdfReport, renders_and_holds_every_findings_title_and_citation) {
    if (!havePoppler()) GTEST_SKIP() << "poppler-utils (pdftotext, pdftoppm) is not installed";
    TempDir dir("pdf");
    auto s = makeSample(dir.path(), " (with parentheses) and a back\\slash, caf\xC3\xA9 \xE5\xAE\x89");
    {
        ReviewSession r(*s.store, "ana");
        r.setStatus(s.findings[1], FindingStatus::Confirmed);
        auto f = *r.finding(s.findings[2]);
        f.corrective_action = "Clear the walkway (daily) \xE2\x80\x94 foreman\xE2\x80\x99s job";
        r.editFinding(f);
    }
    const auto snap = loadSnapshot(*s.store);
    const auto pdf_path = dir / "report.pdf";
    {
        const auto bytes = exportPdf(snap, {}, true);  // with the frame table: the captions' odd characters
        std::FILE* f = std::fopen(pdf_path.c_str(), "wb");
        ASSERT_TRUE(f);
        std::fwrite(bytes.data(), 1, bytes.size(), f);
        std::fclose(f);
        EXPECT_NE(bytes.find("/Filter /DCTDecode"), std::string::npos) << "frames embedded as JPEG";
    }
    if (const char* keep = std::getenv("SITEWALK_REVIEW_KEEP")) std::filesystem::copy_file(
        pdf_path, std::filesystem::path(keep) / "report.pdf", std::filesystem::copy_options::overwrite_existing);
    // pdftoppm renders every page without complaint.
    ASSERT_EQ(run("pdftoppm -r 30 -png '" + pdf_path.string() + "' '" + (dir / "page").string() + "' > '" +
                  (dir / "ppm.log").string() + "'"), 0);
    EXPECT_EQ(readFile(dir / "ppm.log"), "") << "poppler reported problems";
    int pages = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir.path()))
        pages += e.path().extension() == ".png";
    EXPECT_GE(pages, 4);

    const std::string text = folded(pdfText(pdf_path));
    ASSERT_FALSE(text.empty());
    for (const auto& f : snap.findings) {
        EXPECT_NE(text.find(folded(f.title)), std::string::npos) << f.title;
        for (const auto& c : f.clause_ids) EXPECT_NE(text.find(citationLabel(c)), std::string::npos) << c;
    }
    for (const char* t : {"Scene A (simulated)", "Ana Ruiz", "Unitree Go2 EDU (simulated)", "Confirmed",
                          "B1-3AB", "B3-1", "Appendix A", "shall extend at least 3 feet",
                          "(with parentheses) and a back\\slash, caf\xC3\xA9 ?",
                          "Clear the walkway (daily) \xE2\x80\x94 foreman\xE2\x80\x99s job"})
        EXPECT_NE(text.find(t), std::string::npos) << t;
}

// The report a site manager signs, page by page as rendered: the model's summary, a floor
// plan with the walls SLAM mapped, each finding's best photo with its hazard's box drawn,
// citations labelled by their source, and "Page N of M" on every page.
TEST(PdfReport, pages_show_the_summary_the_walls_a_boxed_photo_per_finding_and_page_numbers) {
    if (!havePoppler()) GTEST_SKIP() << "poppler-utils (pdftotext, pdftoppm) is not installed";
    TempDir dir("pdf-pages"), bare("pdf-bare");
    auto s = makeReportSample(dir.path());
    auto b = makeReportSample(bare.path(), false);
    const auto pdf = dir / "report.pdf", pdf_bare = bare / "report.pdf";
    writeFile(pdf, exportPdf(loadSnapshot(*s.store)));
    writeFile(pdf_bare, exportPdf(loadSnapshot(*b.store)));
    if (const char* keep = std::getenv("SITEWALK_REVIEW_KEEP"))
        std::filesystem::copy_file(pdf, std::filesystem::path(keep) / "report_scene.pdf",
                                   std::filesystem::copy_options::overwrite_existing);
    const int pages = pageCount(pdf);
    ASSERT_GE(pages, 6);
    ASSERT_EQ(pageCount(pdf_bare), pages);

    int plan_page = 0, finding_pages = 0, summary_page = 0;
    for (int p = 1; p <= pages; ++p) {
        const std::string text = pageText(pdf, p);
        EXPECT_NE(text.find("Page " + std::to_string(p) + " of " + std::to_string(pages)), std::string::npos) << p;
        if (text.find(kReportSummary) != std::string::npos) summary_page = p;
        if (text.find("Dark grey: walls") != std::string::npos) plan_page = p;
        if (text.find("Location:") == std::string::npos) continue;
        // A finding's page: its photo carries the box (the box's red, 230 25 25, and its tag).
        ++finding_pages;
        const cv::Mat img = pageImage(pdf, p);
        ASSERT_FALSE(img.empty());
        EXPECT_GT(pixelsNear(img, 230, 25, 25, 30), 150) << "page " << p << " shows no hazard box:\n" << text;
    }
    EXPECT_GT(summary_page, 0) << "the model's summary is printed";
    EXPECT_EQ(finding_pages, 3);
    ASSERT_GT(plan_page, 0);
    // The walls are drawn in dark grey (0.3): thousands of pixels on the plan, none without a grid.
    const cv::Mat plan = pageImage(pdf, plan_page), plan_bare = pageImage(pdf_bare, plan_page);
    ASSERT_FALSE(plan.empty());
    ASSERT_FALSE(plan_bare.empty());
    // (Text and the arrow's anti-aliased edges give a few such pixels on any page.)
    const int walls = pixelsNear(plan, 77, 77, 77, 8), none = pixelsNear(plan_bare, 77, 77, 77, 8);
    EXPECT_GT(walls, 2500);
    EXPECT_GT(walls, 10 * none) << none;
    EXPECT_NE(pageText(pdf_bare, plan_page).find("no saved floor grid"), std::string::npos);

    const std::string all = folded(pdfText(pdf));
    for (const char* t : {"29 CFR 1926.1053(b)(1)", "29 CFR 1926.25(a)", "Site policy SITE-4(b)", "Walkways are kept clear",
                          "Foreman told on site; ladder tagged out.", "J. Ortega (foreman)", "2026-12-20",
                          "3.0 m ahead and 1.5 m to the left of the start (within 0.4 m)", "Contents", "Highest risks",
                          "Findings ranked by risk"})
        EXPECT_NE(all.find(t), std::string::npos) << t;
    EXPECT_EQ(all.find("29 CFR SITE"), std::string::npos) << "a site policy is no federal rule";
    // The short text, not the store's "§ SITE-4(b) Housekeeping on this site." lead.
    EXPECT_EQ(all.find("\xC2\xA7 SITE-4(b)"), std::string::npos);
    // The three findings are 4.1-4.3 under "4. Findings".
    EXPECT_NE(all.find("4. Findings"), std::string::npos);
    EXPECT_NE(all.find("4.3 Scrap lumber in the walkway"), std::string::npos);
}

TEST(PdfReport, the_outline_has_a_bookmark_per_section_and_per_finding) {
    TempDir dir("pdf-outline");
    auto s = makeReportSample(dir.path());
    const auto objects = pdfObjects(exportPdf(loadSnapshot(*s.store)));
    ASSERT_TRUE(objects.count(1));
    EXPECT_NE(objects.at(1).find("/PageMode /UseOutlines"), std::string::npos);
    const int root = refAfter(objects.at(1), "/Outlines");
    ASSERT_TRUE(objects.count(root)) << objects.at(1);
    const auto children = [&](int parent) {
        std::vector<std::pair<std::string, int>> out;
        for (int e = refAfter(objects.at(parent), "/First"); e > 0 && out.size() < 100; e = refAfter(objects.at(e), "/Next")) {
            EXPECT_TRUE(objects.count(e));
            EXPECT_EQ(refAfter(objects.at(e), "/Parent"), parent);
            EXPECT_NE(objects.at(e).find("/Dest ["), std::string::npos);
            out.emplace_back(titleOf(objects.at(e)), e);
        }
        return out;
    };
    const auto top = children(root);
    std::vector<std::string> titles;
    for (const auto& [t, e] : top) titles.push_back(t);
    EXPECT_EQ(titles, (std::vector<std::string>{"Cover", "Contents", "1. Executive summary", "2. Findings ranked by risk",
                                                "3. Floor plan of the walk", "4. Findings", "Appendix A. Edit history"}));
    ASSERT_EQ(top.size(), 7u);
    const auto findings = children(top[5].second);
    ASSERT_EQ(findings.size(), 3u);
    EXPECT_EQ(findings[0].first, "4.1  Ladder side rails too short \\(B1\\)");
    EXPECT_EQ(findings[2].first.rfind("4.3  Scrap lumber", 0), 0u);
}

// Frames are numbered by index everywhere; the per-frame table is an appendix on request.
TEST(PdfReport, frames_go_by_index_and_the_frame_table_is_only_there_on_request) {
    if (!havePoppler()) GTEST_SKIP() << "poppler-utils (pdftotext, pdftoppm) is not installed";
    TempDir dir("pdf-frames");
    auto s = makeReportSample(dir.path());
    const auto snap = loadSnapshot(*s.store);
    ASSERT_NE(snap.frames[1].frame.id, snap.frames[1].frame.index) << "ids and indices must differ for this test";
    writeFile(dir / "plain.pdf", exportPdf(snap));
    writeFile(dir / "table.pdf", exportPdf(snap, {}, true));
    const std::string plain = folded(pdfText(dir / "plain.pdf")), table = folded(pdfText(dir / "table.pdf"));
    // The ladder's frames are indices 1 and 2 (row ids 2 and 3): photos, trace labels, evidence.
    for (const char* t : {"Frame 1, t = ", "B1-3AB", "Evidence: frames 1, 2"}) EXPECT_NE(plain.find(t), std::string::npos) << t;
    EXPECT_EQ(plain.find("Evidence: frames 2, 3"), std::string::npos);
    // The distinct reason once, with its frames.
    const std::string reason = "The ladder does not extend above the landing.";
    EXPECT_NE(plain.find(reason + " (frame 1)"), std::string::npos) << plain;
    // Captions appear only in the frame table.
    EXPECT_EQ(plain.find("a worker on an extension ladder"), std::string::npos);
    EXPECT_EQ(plain.find("Frame table"), std::string::npos);
    EXPECT_NE(table.find("Appendix A. Frame table"), std::string::npos);
    EXPECT_NE(table.find("a worker on an extension ladder"), std::string::npos);
    EXPECT_NE(table.find("Appendix B. Edit history"), std::string::npos);
    // The exporter's option, off unless asked for.
    EXPECT_EQ(ExportOptions{}.frame_table, false);
    EXPECT_EQ(renderExport(snap, ExportFormat::Pdf, {}, {true, true}).size(), exportPdf(snap, {}, true).size());
    // CSV and JSON always carry the frames, by index.
    const std::string csv = exportCsv(snap);
    EXPECT_NE(csv.find(",1; 2,"), std::string::npos) << csv;
    const std::string json = exportJson(snap, {false});
    EXPECT_NE(json.find("\"index\": 5"), std::string::npos);
}

// An inspection whose every frame failed analysis has no findings because nothing was
// checked: every report format says the analysis failed where it would say "no finding".
TEST(PdfReport, an_inspection_whose_every_frame_failed_says_the_analysis_failed_not_no_finding) {
    if (!havePoppler()) GTEST_SKIP() << "poppler-utils (pdftotext, pdftoppm) is not installed";
    TempDir dir("pdf-failed");
    InspectionInfo info;
    info.site = "Scene A (simulated)";
    info.started_at = Timestamp::fromSeconds(1.7e9);
    auto store = InspectionStore::create(dir.path(), info);
    for (int i = 0; i < 3; ++i) {
        FrameRecord f;
        f.index = i;
        f.stamp = Timestamp::fromSeconds(10.0 + i);
        f.width = 160;
        f.height = 120;
        const Id id = store->addFrame(f, makeJpeg(160, 120, i));
        AssessmentRecord a;
        a.frame_id = id;
        a.status = AssessmentStatus::Failed;
        a.reason = "caption (B1) failed: the model server refused the request";
        store->addAssessment(a);
    }
    const auto snap = loadSnapshot(*store);
    EXPECT_TRUE(analysisCounts(snap).failedEntirely());
    EXPECT_EQ(analysisCounts(snap).failed, 3);
    writeFile(dir / "failed.pdf", exportPdf(snap));
    const std::string pdf = folded(pdfText(dir / "failed.pdf"));
    EXPECT_NE(pdf.find("The analysis failed: no frame could be assessed."), std::string::npos) << pdf;
    EXPECT_NE(pdf.find("none of the 3 frames sent to the models could be assessed"), std::string::npos) << pdf;
    EXPECT_EQ(pdf.find("No finding needs action"), std::string::npos) << pdf;
    for (const auto format : {ExportFormat::Html, ExportFormat::Markdown}) {
        const std::string text = folded(renderExport(snap, format));
        EXPECT_NE(text.find("none of the 3 frames sent to the models could be assessed"), std::string::npos) << text;
        EXPECT_EQ(text.find("No finding needs action"), std::string::npos) << text;
        EXPECT_EQ(text.find("No findings."), std::string::npos) << text;
    }
    // One frame assessed: the usual words again.
    AssessmentRecord ok;
    ok.frame_id = snap.frames[0].frame.id;
    ok.status = AssessmentStatus::Ok;
    ok.label = SafetyLabel::Safe;
    ok.severity = 1;
    store->addAssessment(ok);
    const auto again = loadSnapshot(*store);
    EXPECT_FALSE(analysisCounts(again).failedEntirely());
    EXPECT_EQ(emptyFindingsText(again), "No finding needs action.");
}
