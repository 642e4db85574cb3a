// Imports of a file that came from someone else (issue 21): refused in words, never a crash,
// and nothing left behind in the folder it was to go to.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <tuple>

#include "core/review/json_export.hpp"
#include "core/review/json_import.hpp"
#include "core/review/record_json.hpp"
#include "review_fixture.hpp"

using namespace sitewalk::core;
using namespace sitewalk::core::review;
using namespace sitewalk::core::review::test;

namespace {

std::string exportOf(const InspectionStore& store) { return exportJson(loadSnapshot(store)); }

std::string nested(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

// The import's message for `text`, or "" when it imported.
std::string importError(const std::string& text, const std::filesystem::path& dir) {
    try {
        importJson(text, dir);
    } catch (const ImportError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(HostileImport, nesting_is_measured_outside_strings_only) {
    EXPECT_FALSE(nestsDeeperThan(R"({"a":[1,{"b":[]}]})", 4));
    EXPECT_TRUE(nestsDeeperThan(R"({"a":[1,{"b":[]}]})", 3));
    EXPECT_FALSE(nestsDeeperThan(R"({"a":"[[[[[[[\"[[[[[[{{{{"})", 1));
    EXPECT_TRUE(nestsDeeperThan(nested(100'000), kMaxJsonDepth));
    EXPECT_FALSE(nestsDeeperThan(nested(kMaxJsonDepth), kMaxJsonDepth));
}

// 100 000 levels of [ in the settings overflowed the stack when the import copied and dumped them.
TEST(HostileImport, a_document_nested_100000_deep_is_refused_in_words) {
    TempDir a("deep-src"), b("deep-dst");
    auto s = makeSample(a.path());
    auto j = nlohmann::ordered_json::parse(exportOf(*s.store));
    j["inspection"]["settings"] = "@DEEP@";
    std::string text = j.dump();
    text.replace(text.find("\"@DEEP@\""), 8, nested(100'000));
    const std::string message = importError(text, b.path());
    EXPECT_NE(message.find("nests lists or objects more than 64 levels deep"), std::string::npos) << message;
    EXPECT_FALSE(std::filesystem::exists(b.path()));
    // The same file with the nesting in a caption's text field (a string) imports.
    j["inspection"]["settings"] = nlohmann::ordered_json::object();
    j["frames"][0]["caption"]["text"] = nested(100'000);
    EXPECT_EQ(importError(j.dump(), b.path()), "");
}

// Settings nested 100 000 deep in someone else's inspection folder: the JSON export parsed and
// copied them, and overflowed the stack. They are exported as text and import again.
TEST(HostileImport, deeply_nested_settings_in_a_store_are_exported_as_text) {
    TempDir a("deep-store"), b("deep-again");
    auto s = makeSample(a.path());
    s.store->setSettings(nested(100'000));
    const std::string text = exportOf(*s.store);
    const auto j = nlohmann::ordered_json::parse(text);
    EXPECT_TRUE(j["inspection"]["settings"].is_string());
    auto imported = importJson(text, b.path());
    EXPECT_EQ(imported->info().settings_json, nested(100'000));
    EXPECT_TRUE(exportOf(*imported) == text);
}

// get<int>() kept the low 32 bits: a finding's frame 2^32 became frame 0, and was imported so.
TEST(HostileImport, a_number_past_what_its_field_holds_is_refused_naming_the_record) {
    TempDir a("big-src"), b("big-dst");
    auto s = makeSample(a.path());
    const auto good = nlohmann::ordered_json::parse(exportOf(*s.store));
    ASSERT_EQ(good["frames"][0]["index"], 0);
    using Ptr = nlohmann::ordered_json::json_pointer;
    const std::uint64_t two32 = std::uint64_t{1} << 32;
    const std::vector<std::tuple<Ptr, nlohmann::ordered_json, std::string>> cases{
        {Ptr("/findings/0/frames/0"), two32, "finding 1 refers to frame 4294967296, which the file does not hold"},
        {Ptr("/findings/0/frames/0"), UINT64_MAX, "finding 1 refers to frame 18446744073709551615, which"},
        {Ptr("/findings/0/frames/0"), -1, "finding 1 refers to frame -1, which the file does not hold"},
        {Ptr("/model_calls/0/frame"), two32, "model call 1 refers to frame 4294967296, which the file does not hold"},
        {Ptr("/frame_truth/0/frame"), two32 + 1, "an entry of \"frame_truth\" refers to frame 4294967297"},
        {Ptr("/frames/0/rules/model_call"), two32 + 1, "the rule set of frame 0 refers to model call 4294967297"},
        {Ptr("/frames/1/index"), two32 + 1,
         "a frame's \"index\" is 4294967297, which is not a whole number from -2147483648 to 2147483647"},
        {Ptr("/frames/1/width"), 1e300, "frame 1's \"width\" is 1e+300, which is not a whole number"},
        {Ptr("/findings/0/severity"), two32 + 4, "finding 1's \"severity\" is 4294967300, which is not a whole number"},
        {Ptr("/findings/1/number"), two32 + 2, "a finding's \"number\" is 4294967298"},
        {Ptr("/findings/0/locked"), 1, "finding 1's \"locked\" should be true or false"},
    };
    for (const auto& [at, value, message] : cases) {
        ASSERT_TRUE(good.contains(at)) << at.to_string();
        auto j = good;
        j[at] = value;
        const std::string m = importError(j.dump(), b.path());
        EXPECT_NE(m.find("not a SiteWalk inspection export we can read"), std::string::npos) << at.to_string() << ": " << m;
        EXPECT_NE(m.find(message), std::string::npos) << at.to_string() << ": " << m;
        EXPECT_FALSE(std::filesystem::exists(b.path())) << at.to_string();
    }
    // A whole number written as 3.0 still reads.
    auto j = good;
    j["findings"][0]["severity"] = 3.0;
    EXPECT_EQ(importError(j.dump(), b.path()), "");
}

// An import killed half-way left a valid-looking inspection with part of the file (or none of
// it) in the folder, and the next import refused the folder as not empty.
TEST(HostileImport, a_killed_import_leaves_the_folder_as_it_was_and_the_next_one_completes) {
    TempDir a("kill-src"), parent("kill-dst");
    auto s = makeSample(a.path());
    const std::string text = exportOf(*s.store);
    for (const bool existed : {false, true}) {
        const auto target = parent.path() / (existed ? "empty-folder" : "new-folder");
        if (existed) std::filesystem::create_directories(target);
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            try {
                importJson(text, target, [](int done, int) {
                    if (done == 3) ::raise(SIGKILL);  // half-way through the frames
                    return true;
                });
            } catch (...) {
            }
            ::_exit(0);
        }
        int status = 0;
        ::waitpid(child, &status, 0);
        ASSERT_TRUE(WIFSIGNALED(status));
        if (existed) EXPECT_TRUE(std::filesystem::is_empty(target));
        else EXPECT_FALSE(std::filesystem::exists(target));
        EXPECT_FALSE(InspectionStore::isInspection(target));

        auto imported = importJson(text, target);
        EXPECT_EQ(imported->frameCount(), 6);
        EXPECT_EQ(imported->integrityCheck(), "ok");
        EXPECT_TRUE(exportOf(*imported) == text);
        EXPECT_FALSE(std::filesystem::exists(parent.path() / ("." + target.filename().string() + ".importing")));
    }
}
