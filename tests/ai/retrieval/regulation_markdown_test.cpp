#include <gtest/gtest.h>

#include <map>

#include "ai/retrieval/regulation_markdown.hpp"

using namespace sitewalk::ai::retrieval;

namespace {

std::map<std::string, Clause> parse(const std::string& md) {
    std::map<std::string, Clause> out;
    for (auto& c : parseRegulationMarkdown(md, "osha-1926", "test.md")) out.emplace(c.citation, c);
    return out;
}

std::vector<std::string> citations(const std::string& md) {
    std::vector<std::string> out;
    for (auto& c : parseRegulationMarkdown(md, "osha-1926", "test.md")) out.push_back(c.citation);
    return out;
}

}  // namespace

TEST(RegulationMarkdown, nests_letters_numbers_romans_and_capitals) {
    const auto c = citations(
        "##### § 1926.9 Test. #####\n\n(a) First.\n\n(1) One.\n\n(i) Roman one.\n\n(ii) Roman two.\n\n"
        "(A) Capital.\n\n(2) Two.\n\n(b) Second.\n");
    const std::vector<std::string> want{"1926.9(a)", "1926.9(a)(1)", "1926.9(a)(1)(i)", "1926.9(a)(1)(ii)",
                                        "1926.9(a)(1)(ii)(A)", "1926.9(a)(2)", "1926.9(b)"};
    EXPECT_EQ(c, want);
}

TEST(RegulationMarkdown, carries_section_title_heading_and_parent_lead_in) {
    const auto c = parse(
        "##### § 1926.1053 Ladders. #####\n\n(b) *Use.* The following apply to all ladders.\n\n"
        "(1) When portable ladders are used for access, the rails extend 3 feet.\n");
    ASSERT_EQ(c.count("1926.1053(b)(1)"), 1u);
    const Clause& k = c.at("1926.1053(b)(1)");
    EXPECT_EQ(k.section, "1926.1053");
    EXPECT_EQ(k.section_title, "Ladders.");
    EXPECT_EQ(k.context, "Use.");
    EXPECT_EQ(c.at("1926.1053(b)").heading, "Use.");
    EXPECT_NE(k.text.find("portable ladders"), std::string::npos);
    EXPECT_EQ(k.file, "test.md");
    EXPECT_EQ(k.line, 5);
}

TEST(RegulationMarkdown, splits_several_markers_on_one_line) {
    const auto c = citations(
        "##### § 1926.404 Wiring. #####\n\n"
        "(a) *Use of conductors* - (1) *Identification.* A conductor shall be identifiable.\n\n"
        "(2) *Polarity.* No reversed polarity.\n\n"
        "(b) *Branch circuits* - (1) *Ground-fault protection* - (i) *General.* Use GFCIs.\n\n"
        "(3)(i) Rungs spaced 10 inches.\n\n(ii) Step stools 8 inches.\n");
    const std::vector<std::string> want{"1926.404(a)(1)", "1926.404(a)(2)", "1926.404(b)(1)(i)",
                                        "1926.404(b)(3)(i)", "1926.404(b)(3)(ii)"};
    EXPECT_EQ(c, want);
}

TEST(RegulationMarkdown, reads_a_marker_inside_the_italic_heading) {
    const auto c = parse("##### § 1926.501 Duty. #####\n\n(b) *(1) Unprotected sides and edges.* Each employee 6 feet up.\n");
    ASSERT_EQ(c.count("1926.501(b)(1)"), 1u);
    EXPECT_EQ(c.at("1926.501(b)(1)").heading, "Unprotected sides and edges.");
}

TEST(RegulationMarkdown, reads_a_plain_heading_before_the_first_child) {
    const auto c = parse("##### § 1926.552 Hoists. #####\n\n(c) Personnel hoists.\n\n"
                         "(14) Ropes: (i) At least three ropes.\n\n(ii) Half-inch diameter.\n");
    ASSERT_EQ(c.count("1926.552(c)(14)(i)"), 1u);
    EXPECT_EQ(c.at("1926.552(c)(14)(i)").text, "At least three ropes.");
    EXPECT_NE(c.at("1926.552(c)(14)(ii)").context.find("Ropes:"), std::string::npos);
}

TEST(RegulationMarkdown, tells_letter_i_from_roman_i_by_what_follows) {
    // After (h), "(i)" followed by "(ii)" is a roman sub-paragraph ...
    auto c = citations("##### § 1.1 T. #####\n\n(h) H.\n\n(1) One.\n\n(i) Roman.\n\n(ii) Roman two.\n");
    EXPECT_EQ(c.back(), "1.1(h)(1)(ii)");
    // ... and without an "(ii)" it is the letter after (h).
    c = citations("##### § 1.1 T. #####\n\n(h) H.\n\n(1) One.\n\n(i) Letter i.\n\n(1) One of i.\n");
    EXPECT_EQ(c.back(), "1.1(i)(1)");
}

TEST(RegulationMarkdown, tells_letter_v_from_roman_v) {
    auto c = citations("##### § 1.1 T. #####\n\n(a) A.\n\n(1) One.\n\n(iv) Four.\n\n(v) Five.\n");
    EXPECT_EQ(c.back(), "1.1(a)(1)(v)");
    c = citations("##### § 1.1 T. #####\n\n(u) U.\n\n(v) V.\n");
    EXPECT_EQ(c.back(), "1.1(v)");
}

TEST(RegulationMarkdown, italic_numbers_are_the_fifth_level_even_when_the_source_drops_the_italics) {
    const auto c = citations("##### § 1.1 T. #####\n\n(f) F.\n\n(7) Seven.\n\n(iv) Four.\n\n(C) C.\n\n"
                             "(*1*) Tools;\n\n(2) Cord equipment;\n\n(*3*) X-ray.\n");
    const std::vector<std::string> want{"1.1(f)", "1.1(f)(7)", "1.1(f)(7)(iv)", "1.1(f)(7)(iv)(C)",
                                        "1.1(f)(7)(iv)(C)(1)", "1.1(f)(7)(iv)(C)(2)", "1.1(f)(7)(iv)(C)(3)"};
    EXPECT_EQ(c, want);
}

TEST(RegulationMarkdown, notes_and_tables_join_the_paragraph_above_and_history_is_dropped) {
    const auto c = parse("##### § 1.1 T. #####\n\n(a) Cords.\n\nNote:\n\nSee Table 400-4.\n\n"
                         "|Rating|Limit|\n|---|---|\n|15|20|\n\n[51 FR 25318, July 11, 1986]\n");
    ASSERT_EQ(c.size(), 1u);
    const std::string& t = c.at("1.1(a)").text;
    EXPECT_NE(t.find("See Table 400-4."), std::string::npos);
    EXPECT_NE(t.find("15"), std::string::npos);
    EXPECT_EQ(t.find("|"), std::string::npos);
    EXPECT_EQ(t.find("FR"), std::string::npos);
}

TEST(RegulationMarkdown, text_without_paragraphs_is_cited_by_section) {
    const auto c = parse("##### § 1926.26 Illumination. #####\n\nConstruction areas shall be lighted.\n");
    ASSERT_EQ(c.count("1926.26"), 1u);
    EXPECT_EQ(c.at("1926.26").text, "Construction areas shall be lighted.");
}

TEST(RegulationMarkdown, text_before_any_section_heading_is_an_error_naming_the_line) {
    try {
        parseRegulationMarkdown("# My rules\n\n(a) Wear a hat.\n", "site-policies", "mine.md");
        FAIL() << "expected RegulationFormatError";
    } catch (const RegulationFormatError& e) {
        EXPECT_NE(std::string(e.what()).find("mine.md:3"), std::string::npos) << e.what();
    }
}

TEST(RegulationMarkdown, several_sections_in_one_file) {
    const auto c = citations("##### § SITE-1 A. #####\n\n(a) One.\n\n##### § SITE-2 B. #####\n\n(a) Two.\n");
    const std::vector<std::string> want{"SITE-1(a)", "SITE-2(a)"};
    EXPECT_EQ(c, want);
}
