#include <gtest/gtest.h>

#include "core/review/text_codec.hpp"

using namespace sitewalk::core::review;

TEST(HtmlEscape, turns_markup_into_text) {
    EXPECT_EQ(htmlEscape("<script>alert('x')</script> & \"y\""),
              "&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt; &amp; &quot;y&quot;");
}

TEST(CsvField, quotes_only_fields_that_need_it_per_rfc4180) {
    EXPECT_EQ(csvField("plain"), "plain");
    EXPECT_EQ(csvField("a,b"), "\"a,b\"");
    EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
    EXPECT_EQ(csvField("two\nlines"), "\"two\nlines\"");
    // Formula cells (issue 21) are kept as text.
    EXPECT_EQ(csvField("=HYPERLINK(\"http://x\",\"y\")"), "\"'=HYPERLINK(\"\"http://x\"\",\"\"y\"\")\"");
    EXPECT_EQ(csvField("+cmd|' /C calc'!A0"), "\"'+cmd|' /C calc'!A0\"");
    EXPECT_EQ(csvField("@SUM(A1:A9)"), "\"'@SUM(A1:A9)\"");
    EXPECT_EQ(csvField("-2+3"), "\"'-2+3\"");
    EXPECT_EQ(csvField("\t=1"), "\"'\t=1\"");
    EXPECT_EQ(csvField("a = b"), "a = b");  // only the first character counts
    EXPECT_EQ(csvField("4"), "4");
}

TEST(MarkdownEscape, keeps_links_and_html_from_forming) {
    const auto out = markdownEscape("[x](http://e) <b>*bold*</b> | #");
    EXPECT_EQ(out.find("<b>"), std::string::npos);
    EXPECT_NE(out.find("\\[x\\]"), std::string::npos);
    EXPECT_NE(out.find("\\*bold\\*"), std::string::npos);
    EXPECT_NE(out.find("\\|"), std::string::npos);
}

TEST(Base64, round_trips_every_length) {
    for (std::size_t n = 0; n < 20; ++n) {
        std::vector<std::uint8_t> in(n);
        for (std::size_t i = 0; i < n; ++i) in[i] = static_cast<std::uint8_t>(i * 37 + 11);
        std::vector<std::uint8_t> out;
        ASSERT_TRUE(base64Decode(base64Encode(in), out)) << n;
        EXPECT_EQ(out, in) << n;
    }
    EXPECT_EQ(base64Encode(std::vector<std::uint8_t>{'M', 'a', 'n'}), "TWFu");
    std::vector<std::uint8_t> out;
    EXPECT_FALSE(base64Decode("TW$u", out));
}

TEST(WinAnsi, maps_latin1_and_typographic_quotes_and_replaces_the_rest) {
    EXPECT_EQ(toWinAnsi("caf\xC3\xA9"), "caf\xE9");                   // é
    EXPECT_EQ(toWinAnsi("\xE2\x80\x9Cquoted\xE2\x80\x9D"), "\x93quoted\x94");
    EXPECT_EQ(toWinAnsi("\xE2\x82\xAC"), "\x80");                      // €
    EXPECT_EQ(toWinAnsi("\xE5\xAE\x89\xE5\x85\xA8"), "??");            // 安全
    EXPECT_EQ(toWinAnsi("a\tb\nc"), "a b c");
    EXPECT_EQ(toWinAnsi("bad \xFF byte"), "bad ? byte");
}

TEST(WinAnsi, spells_out_common_symbols_the_code_page_lacks) {
    EXPECT_EQ(toWinAnsi("height \xE2\x89\xA4 2 m"), "height <= 2 m");          // ≤
    EXPECT_EQ(toWinAnsi("\xE2\x89\xA5 6 ft"), ">= 6 ft");                        // ≥
    EXPECT_EQ(toWinAnsi("B16 \xE2\x86\x92 rule"), "B16 -> rule");                // →
    EXPECT_EQ(toWinAnsi("\xE2\x88\x92" "3.5"), "-3.5");                          // minus sign
    EXPECT_EQ(toWinAnsi("1926\xE2\x80\xAF" "451"), "1926 451");                  // narrow nbsp
    EXPECT_EQ(toWinAnsi("\xE2\x9C\x93 done"), "OK done");                        // ✓
    EXPECT_EQ(toWinAnsi("30 \xE2\x84\x83"), "30 \xB0" "C");                      // ℃
    EXPECT_EQ(toWinAnsi("\xEF\xBB\xBFtext"), "text");                             // BOM
    EXPECT_EQ(toWinAnsi("\xE2\x98\x83"), "?");                                   // ☃ stays '?'
}

TEST(FixedNumber, ignores_locale_and_never_prints_minus_zero) {
    EXPECT_EQ(fixed(3.14159, 2), "3.14");
    EXPECT_EQ(fixed(-0.0001, 1), "0.0");
    EXPECT_EQ(offsetText(12.04), "12.0 s");
    EXPECT_EQ(offsetText(62.5), "1:02.5");
}

// U+202E and control characters passed raw into the HTML, Markdown and CSV exports (issue 21).
TEST(ControlCharacters, bidi_overrides_and_controls_become_replacement_characters) {
    const std::string rlo = "\xE2\x80\xAE", fffd = "\xEF\xBF\xBD";
    EXPECT_EQ(withoutControls("invoice" + rlo + "fdp.exe"), "invoice" + fffd + "fdp.exe");
    EXPECT_EQ(withoutControls("a\x1b[2Jb\x07" "c\x7F"), "a" + fffd + "[2Jb" + fffd + "c" + fffd);
    EXPECT_EQ(withoutControls(std::string("x\0y", 3)), "x" + fffd + "y");
    EXPECT_EQ(withoutControls("\xC2\x9B" "31m"), fffd + "31m");                                 // C1 CSI
    EXPECT_EQ(withoutControls("\xE2\x81\xA6" "ab\xE2\x81\xA9"), fffd + "ab" + fffd);            // isolates
    EXPECT_EQ(withoutControls("\xE2\x80\xAA\xE2\x80\xAB\xE2\x80\xAC\xE2\x80\xAD"), fffd + fffd + fffd + fffd);
    // What readers need stays: tab and line ends, accents, right-to-left letters, marks, dashes.
    const std::string kept = "caf\xC3\xA9\t\xD7\xA9\xD7\x9C\xD7\x95\xD7\x9D \xE2\x80\x8F \xE2\x80\x94 \xC2\xA0x\r\n";
    EXPECT_EQ(withoutControls(kept), kept);

    EXPECT_EQ(htmlEscape("a" + rlo + "<b>"), "a" + fffd + "&lt;b&gt;");
    EXPECT_EQ(markdownEscape("a" + rlo + "*b\x1b"), "a" + fffd + "\\*b" + fffd);
    EXPECT_EQ(csvField("a" + rlo + "b"), "a" + fffd + "b");
    EXPECT_EQ(csvField(rlo + "=1+1"), fffd + "=1+1");
    EXPECT_EQ(csvField("two\nlines\x1b"), "\"two\nlines" + fffd + "\"");
}
