// sitewalk-cli export and import, run as processes the way a user runs them.
#include <gtest/gtest.h>

#include <cstdlib>

#include "review_fixture.hpp"

using namespace sitewalk::core::review::test;

namespace {

int cli(const std::string& args, const std::filesystem::path& log) {
    const std::string cmd = std::string("'") + SITEWALK_CLI + "' " + args + " > '" + log.string() + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace

TEST(CliExport, json_export_import_export_is_byte_identical) {
    TempDir dir("cli-rt");
    { auto s = makeSample(dir / "insp"); }
    const auto log = dir / "log.txt";
    ASSERT_EQ(cli("export '" + (dir / "insp").string() + "' --format json --out '" + (dir / "a.json").string() + "'", log), 0)
        << readFile(log);
    EXPECT_NE(readFile(log).find("100%"), std::string::npos) << "progress is printed";
    ASSERT_EQ(cli("import '" + (dir / "a.json").string() + "' --out '" + (dir / "copy").string() + "'", log), 0)
        << readFile(log);
    ASSERT_EQ(cli("export '" + (dir / "copy").string() + "' --out '" + (dir / "b.json").string() + "' --quiet", log), 0)
        << readFile(log);
    EXPECT_TRUE(readFile(dir / "a.json") == readFile(dir / "b.json"));
}

TEST(CliExport, every_format_is_written_and_bad_usage_says_what_to_do) {
    TempDir dir("cli-fmt");
    { auto s = makeSample(dir / "insp"); }
    const auto log = dir / "log.txt";
    for (const char* fmt : {"pdf", "html", "md", "csv", "json", "bcfzip"}) {
        const auto out = dir / (std::string("r.") + fmt);
        EXPECT_EQ(cli("export '" + (dir / "insp").string() + "' --format " + fmt + " --out '" + out.string() + "' --quiet", log), 0)
            << fmt << readFile(log);
        EXPECT_TRUE(std::filesystem::exists(out)) << fmt;
    }
    EXPECT_EQ(cli("export '" + (dir / "insp").string() + "' --format docx --out x.docx", log), 2);
    EXPECT_NE(readFile(log).find("pdf, html, md, json, csv or bcf"), std::string::npos);
    EXPECT_EQ(cli("export '" + (dir / "nowhere").string() + "' --out '" + (dir / "x.pdf").string() + "'", log), 1);
    EXPECT_EQ(cli("import '" + (dir / "r.csv").string() + "' --out '" + (dir / "bad").string() + "'", log), 1);
    EXPECT_NE(readFile(log).find("not a SiteWalk inspection export"), std::string::npos) << readFile(log);
}
