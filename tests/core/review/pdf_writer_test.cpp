#include <gtest/gtest.h>

#include "core/review/helvetica_metrics.hpp"
#include "core/review/jpeg_info.hpp"
#include "core/review/pdf_writer.hpp"
#include "review_fixture.hpp"

using namespace sitewalk::core::review;

TEST(PdfEscape, escapes_parentheses_backslash_and_non_ascii) {
    EXPECT_EQ(pdfEscape("a(b)c\\d"), "a\\(b\\)c\\\\d");
    EXPECT_EQ(pdfEscape("\xE9"), "\\351");
    EXPECT_EQ(pdfEscape("\n"), "\\012");
}

TEST(HelveticaMetrics, widths_match_the_font_metrics) {
    EXPECT_DOUBLE_EQ(textWidth("A", PdfFont::Helvetica, 1000), 667);
    EXPECT_DOUBLE_EQ(textWidth("i", PdfFont::Helvetica, 1000), 222);
    EXPECT_DOUBLE_EQ(textWidth("W", PdfFont::HelveticaBold, 10), 9.44);
    EXPECT_DOUBLE_EQ(textWidth("  ", PdfFont::Helvetica, 10), 5.56);
}

TEST(WrapText, breaks_at_spaces_within_the_width) {
    const std::string text = "the quick brown fox jumps over the lazy dog again and again";
    const auto lines = wrapText(text, PdfFont::Helvetica, 10, 100);
    ASSERT_GT(lines.size(), 2u);
    std::string joined;
    for (const auto& l : lines) {
        EXPECT_LE(textWidth(l, PdfFont::Helvetica, 10), 100.0) << l;
        joined += (joined.empty() ? "" : " ") + l;
    }
    EXPECT_EQ(joined, text);
}

TEST(WrapText, breaks_a_word_longer_than_the_line) {
    const std::string word(200, 'm');
    const auto lines = wrapText(word, PdfFont::Helvetica, 10, 100);
    ASSERT_GT(lines.size(), 1u);
    std::size_t total = 0;
    for (const auto& l : lines) {
        EXPECT_LE(textWidth(l, PdfFont::Helvetica, 10), 100.0);
        total += l.size();
    }
    EXPECT_EQ(total, word.size());
}

TEST(Elide, cuts_with_dots_only_when_needed) {
    EXPECT_EQ(elide("short", PdfFont::Helvetica, 10, 200), "short");
    const auto cut = elide(std::string(100, 'x'), PdfFont::Helvetica, 10, 50);
    EXPECT_LE(textWidth(cut, PdfFont::Helvetica, 10), 50.0);
    EXPECT_EQ(cut.substr(cut.size() - 3), "...");
}

TEST(JpegInfo, reads_the_size_of_a_real_jpeg_and_rejects_other_bytes) {
    const auto jpeg = sitewalk::core::review::test::makeJpeg(64, 48, 1);
    const auto info = readJpegInfo(jpeg);
    ASSERT_TRUE(info);
    EXPECT_EQ(info->width, 64);
    EXPECT_EQ(info->height, 48);
    EXPECT_EQ(info->components, 3);
    const std::vector<std::uint8_t> png{0x89, 'P', 'N', 'G', 0, 0, 0, 0};
    EXPECT_FALSE(readJpegInfo(png));
    EXPECT_FALSE(readJpegInfo(std::span(jpeg).first(20)));
}

TEST(PdfWriter, writes_a_well_formed_file_with_a_correct_xref) {
    PdfWriter w;
    w.beginPage();
    w.text(50, 700, PdfFont::Helvetica, 12, "Hello (world)");
    w.rect(50, 600, 100, 50, false, true);
    const std::string pdf = w.finish({"T", "A", "S", "C", ""});
    EXPECT_EQ(pdf.rfind("%PDF-1.4", 0), 0u);
    EXPECT_NE(pdf.find("(Hello \\(world\\)) Tj"), std::string::npos);
    // Every xref offset points at "n 0 obj".
    const auto xref = pdf.find("\nxref\n") + 1;
    const auto startxref = pdf.find("startxref\n");
    EXPECT_EQ(std::stoul(pdf.substr(startxref + 10)), xref);
    std::size_t pos = pdf.find("0000000000 65535 f \n", xref) + 20;
    for (int n = 1; pdf.compare(pos, 7, "trailer") != 0; ++n, pos += 20) {
        const auto off = std::stoul(pdf.substr(pos, 10));
        EXPECT_EQ(pdf.compare(off, std::to_string(n).size() + 6, std::to_string(n) + " 0 obj"), 0) << n;
    }
}
