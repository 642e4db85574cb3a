#include <gtest/gtest.h>

#include "core/review/report_exporters.hpp"
#include "core/review/review_session.hpp"
#include "review_fixture.hpp"

using namespace sitewalk::core;
using namespace sitewalk::core::review;
using namespace sitewalk::core::review::test;

namespace {

constexpr const char* kEvil = " <script>alert('pwned')</script> <img src=x onerror=alert(1)>";

Sample evilSample(const std::filesystem::path& dir) {
    auto s = makeSample(dir, kEvil);
    ReviewSession r(*s.store, "<b>mallory</b>");
    auto f = *r.finding(s.findings[0]);
    f.title = std::string("Ladder") + kEvil;
    f.corrective_action = "Fix it & \"report\", then, re-check";
    r.editFinding(f);
    return s;
}

}  // namespace

TEST(HtmlExport, model_and_user_text_shows_as_text) {
    TempDir dir("html");
    auto s = evilSample(dir.path());
    const auto html = exportHtml(loadSnapshot(*s.store));
    EXPECT_EQ(html.find("<script"), std::string::npos);
    EXPECT_EQ(html.find("<img src=x"), std::string::npos);
    EXPECT_EQ(html.find("<b>mallory"), std::string::npos);
    EXPECT_NE(html.find("&lt;script&gt;alert(&#39;pwned&#39;)&lt;/script&gt;"), std::string::npos)
        << "the caption is shown, escaped";
    EXPECT_NE(html.find("Fix it &amp; &quot;report&quot;"), std::string::npos);
    // No script may run even if something slipped through.
    EXPECT_NE(html.find("Content-Security-Policy"), std::string::npos);
}

TEST(HtmlExport, is_self_contained_with_images_map_and_every_finding) {
    TempDir dir("html-full");
    auto s = makeSample(dir.path());
    const auto html = exportHtml(loadSnapshot(*s.store));
    EXPECT_NE(html.find("src=\"data:image/jpeg;base64,/9j/"), std::string::npos);
    EXPECT_EQ(html.find("src=\"http"), std::string::npos);
    EXPECT_NE(html.find("<svg class=\"map\""), std::string::npos);
    for (const char* t : {"Ladder side rails too short (B1)", "Hard hat not worn", "Scrap lumber in the walkway",
                          "29 CFR 1926.1053(b)(1)", "B1-3AB", "Appendix A", "@media print"})
        EXPECT_NE(html.find(t), std::string::npos) << t;
    EXPECT_NE(html.find("no saved floor grid"), std::string::npos);
}

TEST(HtmlExport, shows_the_summary_the_walls_and_labelled_citations) {
    TempDir dir("html-report");
    auto s = makeReportSample(dir.path());
    const auto html = exportHtml(loadSnapshot(*s.store));
    EXPECT_NE(html.find(kReportSummary), std::string::npos);
    // The walls once, as a path in cells, placed in the plan and each finding's inset.
    const auto defs = html.find("<path id=\"walls\"");
    ASSERT_NE(defs, std::string::npos);
    EXPECT_NE(html.find("M0 0h140v3h-140z", defs), std::string::npos) << "the bottom wall, merged into one rectangle";
    std::size_t uses = 0;
    for (auto at = html.find("<use href=\"#walls\""); at != std::string::npos; at = html.find("<use href=\"#walls\"", at + 1))
        ++uses;
    EXPECT_EQ(uses, 4u);  // the plan and three insets
    for (const char* t : {"Site policy SITE-4(b)", "29 CFR 1926.25(a)", "Foreman told on site; ladder tagged out.",
                          "4. Findings", "Highest risks", "3.0 m ahead and 1.5 m to the left of the start"})
        EXPECT_NE(html.find(t), std::string::npos) << t;
    EXPECT_EQ(html.find("29 CFR SITE"), std::string::npos);
}

TEST(CsvExport, one_row_per_finding_with_rfc4180_quoting) {
    TempDir dir("csv");
    auto s = evilSample(dir.path());
    const auto csv = exportCsv(loadSnapshot(*s.store));
    int rows = 0;
    bool in_quotes = false;
    for (std::size_t i = 0; i < csv.size(); ++i) {
        if (csv[i] == '"') in_quotes = !in_quotes;
        if (!in_quotes && csv.compare(i, 2, "\r\n") == 0) ++rows;
    }
    EXPECT_EQ(rows, 4);  // header + 3 findings
    EXPECT_FALSE(in_quotes);
    EXPECT_NE(csv.find("\"Fix it & \"\"report\"\", then, re-check\""), std::string::npos);
    EXPECT_NE(csv.find("1926.1053(b)(1)"), std::string::npos);
    EXPECT_EQ(csv.rfind("label,status,severity", 0), 0u);
}

TEST(MarkdownExport, escapes_markup_and_lists_every_finding) {
    TempDir dir("md");
    auto s = evilSample(dir.path());
    const auto md = exportMarkdown(loadSnapshot(*s.store));
    EXPECT_EQ(md.find("<script"), std::string::npos);
    EXPECT_NE(md.find("&lt;script&gt;"), std::string::npos);
    EXPECT_NE(md.find("Hard hat not worn"), std::string::npos);
    EXPECT_NE(md.find("29 CFR 1926.100(a)"), std::string::npos);
}
