#include <gtest/gtest.h>

#include "ai/eval/labels_csv.hpp"

using namespace sitewalk::ai::eval;
using sitewalk::core::SafetyLabel;

TEST(LabelsCsv, reads_indices_and_file_names_after_a_header) {
    const auto t = parseLabelsCsv("frame,label\n0,safe\n12,UNSAFE\nframe_000003_t0000003.000s.jpg,unsafe\n\n# note\n");
    EXPECT_EQ(t.by_index.at(0), SafetyLabel::Safe);
    EXPECT_EQ(t.by_index.at(12), SafetyLabel::Unsafe);
    EXPECT_EQ(t.lookup(3, "frames/frame_000003_t0000003.000s.jpg"), SafetyLabel::Unsafe);
    EXPECT_EQ(t.lookup(12, "whatever.jpg"), SafetyLabel::Unsafe);
    EXPECT_FALSE(t.lookup(7, "frames/other.jpg").has_value());
}

TEST(LabelsCsv, accepts_other_spellings_separators_and_crlf) {
    const auto t = parseLabelsCsv("1;hazard\r\n2;ok\r\n3;1\r\n");
    EXPECT_EQ(t.by_index.at(1), SafetyLabel::Unsafe);
    EXPECT_EQ(t.by_index.at(2), SafetyLabel::Safe);
    EXPECT_EQ(t.by_index.at(3), SafetyLabel::Unsafe);
}

TEST(LabelsCsv, a_bad_label_names_its_line) {
    try {
        parseLabelsCsv("frame,label\n1,safe\n2,maybe\n");
        FAIL() << "expected LabelsError";
    } catch (const LabelsError& e) {
        EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("maybe"), std::string::npos) << e.what();
    }
}

TEST(LabelsCsv, a_line_with_one_column_is_an_error) {
    EXPECT_THROW(parseLabelsCsv("frame,label\n12\n"), LabelsError);
}

TEST(LabelsCsv, a_missing_file_is_an_error_that_names_it) {
    try {
        loadLabelsCsv("/nonexistent/labels.csv");
        FAIL();
    } catch (const LabelsError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/labels.csv"), std::string::npos);
    }
}
