// Imports of a file that came from someone else (issue 21): refused in words, never a crash,
// and nothing left behind in the folder it was to go to.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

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
