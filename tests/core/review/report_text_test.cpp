#include <gtest/gtest.h>

#include "core/review/report_text.hpp"

using namespace sitewalk::core;
using namespace sitewalk::core::review;

namespace {

HazardPlace at(double x, double y, double u) {
    HazardPlace p;
    p.kind = PlacementKind::Map;
    p.position = Eigen::Vector3d(x, y, 0);
    p.uncertainty_m = u;
    return p;
}

}  // namespace

TEST(ReportText, a_place_reads_in_words_from_the_start) {
    EXPECT_EQ(describePlace(at(4.24, -1.5, 0.4)), "4.2 m ahead and 1.5 m to the right of the start (within 0.4 m)");
    HazardPlace b;
    b.kind = PlacementKind::Bearing;
    b.bearing = Eigen::Vector3d(1, 1, 0).normalized();
    EXPECT_EQ(describePlace(b), "in the direction 45 degrees left of the start's heading, distance unknown");
}

TEST(ReportText, a_citation_is_labelled_by_its_source) {
    EXPECT_EQ(citationLabel("1926.501(b)(1)"), "29 CFR 1926.501(b)(1)");
    EXPECT_EQ(citationLabel("SITE-4(b)"), "Site policy SITE-4(b)");
    EXPECT_EQ(citationLabel("1926.25"), "29 CFR 1926.25");
    EXPECT_EQ(citationLabel("guardrail missing"), "guardrail missing") << "no source it does not have";
    EXPECT_TRUE(isSitePolicy("SITE-12"));
    EXPECT_FALSE(isSitePolicy("1926.1053(b)(1)"));
    EXPECT_FALSE(isSitePolicy("-4"));
    EXPECT_FALSE(isSitePolicy("SITE"));
}

TEST(ReportText, a_clause_shows_its_own_words_cut_at_a_word) {
    const ClauseRecord c{"1926.25(a)", "1926.25", "Housekeeping.",
                         "\xC2\xA7 1926.25(a) Housekeeping. During the course of construction, form and scrap lumber "
                         "shall be kept cleared from work areas."};
    EXPECT_EQ(clauseShortText(c), "During the course of construction, form and scrap lumber shall be kept cleared from work areas.");
    const std::string cut = clauseShortText(c, 40);
    EXPECT_EQ(cut, "During the course of construction, form...");
    // Text without the lead is shown as it is; a cut never splits a UTF-8 character.
    const ClauseRecord plain{"SITE-1", "SITE-1", "", std::string(30, 'x') + "\xC3\xA9\xC3\xA9\xC3\xA9"};
    const std::string t = clauseShortText(plain, 31);
    EXPECT_EQ(t, std::string(30, 'x') + "...");
}

TEST(ReportText, the_summary_is_read_from_the_report_text) {
    ReportRecord r;
    r.rendered_text = "# Safety inspection report\n\nSite: A\n\n## Summary\n\nTwo hazards.\nBoth open.\n\n## Findings\n\n### 1. x\n";
    EXPECT_EQ(reportSummary(r), "Two hazards.\nBoth open.");
    r.rendered_text = "## Summary\n\nOnly this.\n";
    EXPECT_EQ(reportSummary(r), "Only this.");
    r.rendered_text = "Report text";
    EXPECT_EQ(reportSummary(r), "");
}
