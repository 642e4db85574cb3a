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

TEST(FixedNumber, ignores_locale_and_never_prints_minus_zero) {
    EXPECT_EQ(fixed(3.14159, 2), "3.14");
    EXPECT_EQ(fixed(-0.0001, 1), "0.0");
    EXPECT_EQ(offsetText(12.04), "12.0 s");
    EXPECT_EQ(offsetText(62.5), "1:02.5");
}
