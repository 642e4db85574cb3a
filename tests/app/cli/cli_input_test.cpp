// Hostile input files given to sitewalk-cli as a user would (issue 21): refused in words that
// say what to give instead, never an abort or a read until memory runs out.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/core/store/test_util.hpp"
#include "tests/program_run.hpp"

namespace {

using sitewalk::core::test::TempDir;
using sitewalk::test::has;
using sitewalk::test::ProgramRun;

// Under `timeout`, so that a regression that reads for ever fails instead of hanging the suite.
ProgramRun cli(const std::string& args, const std::string& env = "SITEWALK_LANG=en") {
    return sitewalk::test::runProgram("timeout", env, std::string("60 '") + SITEWALK_CLI + "' " + args);
}

}  // namespace

// A folder made the file stream throw (abort, rc 134); /dev/zero was read until memory ran out.
TEST(CliImport, a_folder_or_a_device_is_refused_with_what_to_give) {
    TempDir tmp;
    const std::string out = " --out '" + (tmp.path() / "restored").string() + "'";
    const ProgramRun folder = cli("import '" + tmp.path().string() + "'" + out);
    EXPECT_EQ(folder.rc, 1) << folder.out;
    EXPECT_TRUE(has(folder, "is a folder, not an export. Give the JSON file that sitewalk-cli export --format json wrote."))
        << folder.out;
    const ProgramRun zero = cli("import /dev/zero" + out);
    EXPECT_EQ(zero.rc, 1) << zero.out;
    EXPECT_TRUE(has(zero, "/dev/zero is not a file but a device, pipe or socket. Give the JSON file")) << zero.out;
    const ProgramRun es = cli("import /dev/zero" + out, "SITEWALK_LANG=es");
    EXPECT_EQ(es.rc, 1) << es.out;
    EXPECT_TRUE(has(es, "/dev/zero no es un archivo sino un dispositivo")) << es.out;
    EXPECT_FALSE(std::filesystem::exists(tmp.path() / "restored"));
    const ProgramRun missing = cli("import '" + (tmp.path() / "none.json").string() + "'" + out);
    EXPECT_EQ(missing.rc, 1) << missing.out;
    EXPECT_TRUE(has(missing, "cannot read")) << missing.out;
}

// Text in someone else's store need not be UTF-8: `info --json` stopped with nlohmann's
// type_error 316 (abort, rc 134). The bad bytes are now printed as U+FFFD.
TEST(CliInfo, json_of_a_store_with_invalid_utf8_prints_replacement_characters) {
    TempDir tmp;
    const auto dir = tmp.path() / "insp";
    {
        auto info = sitewalk::core::test::sampleInfo();
        info.site = "Obra \xFF\xFE caf\xC3";
        info.robot = "Go2 \xC0\xAF";
        sitewalk::core::InspectionStore::create(dir, info);
    }
    const ProgramRun json = cli("info '" + dir.string() + "' --json");
    EXPECT_EQ(json.rc, 0) << json.out;
    EXPECT_TRUE(has(json, "\"site\": \"Obra \xEF\xBF\xBD\xEF\xBF\xBD caf\xEF\xBF\xBD\"")) << json.out;
    EXPECT_TRUE(has(json, "\"integrity\": \"ok\"")) << json.out;
    const ProgramRun text = cli("info '" + dir.string() + "'");
    EXPECT_EQ(text.rc, 0) << text.out;
    EXPECT_TRUE(has(text, "site: Obra ")) << text.out;
}
