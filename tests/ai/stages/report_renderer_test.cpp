#include <gtest/gtest.h>

#include "ai/stages/report_renderer.hpp"

using namespace sitewalk::ai::stages;

TEST(SummaryReferences, marks_frames_and_clauses_the_inspection_does_not_contain) {
    std::vector<std::string> notes;
    const std::string s = checkSummaryReferences("Frame 3 and frame 77 break 1926.25(a) and 1926.999(b).", {3},
                                                 {"1926.25(a)"}, &notes);
    EXPECT_NE(s.find("Frame 3 "), std::string::npos);
    EXPECT_NE(s.find("[unverified: frame 77]"), std::string::npos);
    EXPECT_NE(s.find("[unverified: 1926.999(b)]"), std::string::npos);
    EXPECT_NE(s.find(" 1926.25(a) "), std::string::npos);
    EXPECT_EQ(notes.size(), 2u);
}

TEST(RenderReport, each_format_lists_findings_with_frames_and_clauses) {
    ReportContent c;
    c.info.site = "Scene A";
    c.summary = "One hazard.";
    sitewalk::core::FindingRecord f;
    f.title = "Cord in water";
    f.severity = 4;
    f.category = "electrical";
    f.frame_ids = {4, 5};
    f.clause_ids = {"1926.405(a)(2)"};
    f.corrective_action = "Reroute the cord";
    c.findings = {f};
    c.frame_times = {{4, 3.0}, {5, 4.0}};
    // Row ids 4, 5, 9 are frames 3, 4 and 8 of the walk: the text names the frames by index.
    c.frame_index = {{4, 3}, {5, 4}, {9, 8}};
    c.held = {9};
    for (const auto format : sitewalk::core::allValues<sitewalk::core::ReportFormat>()) {
        const char* fmt = sitewalk::core::toString(format);
        c.format = format;
        const std::string text = renderReport(c);
        EXPECT_NE(text.find("Cord in water"), std::string::npos) << fmt;
        EXPECT_NE(text.find("1926.405(a)(2)"), std::string::npos) << fmt;
        EXPECT_NE(text.find("3, 4"), std::string::npos) << fmt;
        EXPECT_EQ(text.find("4, 5"), std::string::npos) << fmt;
        EXPECT_NE(text.find("Held for review"), std::string::npos) << fmt;
        EXPECT_NE(text.find("frames 8."), std::string::npos) << fmt;
    }
    c.format = sitewalk::core::ReportFormat::Log;
    EXPECT_NE(renderReport(c).find("t=3.0-4.0 s"), std::string::npos);
}

// A reply of 300,000 digits overflowed the stack of the std::regex that found references.
TEST(ReportRenderer, a_summary_with_a_huge_number_is_checked_without_a_crash) {
    const std::string digits(300000, '7');
    std::vector<std::string> notes;
    const std::string s = checkSummaryReferences("See frame " + digits + " and 1926." + digits + ".", {3}, {}, &notes);
    EXPECT_NE(s.find("[unverified: frame 777"), std::string::npos);
    EXPECT_NE(s.find("[unverified: 1926.777"), std::string::npos);
    EXPECT_EQ(notes.size(), 2u);
    EXPECT_LT(s.size(), 1000u);  // the unverified references are shortened
}
