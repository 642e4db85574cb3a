#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "ai/retrieval/corpus.hpp"

using namespace sitewalk::ai::retrieval;
namespace fs = std::filesystem;

namespace {

const Corpus& shipped() {
    static const Corpus corpus = Corpus::loadDirectory(fs::path(SITEWALK_SOURCE_DIR) / "regulations");
    return corpus;
}

fs::path tempDir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("sitewalk_corpus_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

void write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
}

}  // namespace

TEST(Corpus, loads_every_osha_section_and_the_site_policies) {
    const Corpus& c = shipped();
    EXPECT_GT(c.size(), 800u);
    const auto sections = c.sections();
    EXPECT_GE(sections.size(), 24u);  // 24 OSHA files plus the example site policy sections
    EXPECT_NE(c.find("SITE-1(a)"), nullptr);
    EXPECT_EQ(c.find("SITE-1(a)")->source, "site-policies");
    EXPECT_EQ(c.find("1926.25(a)")->source, "osha-1926");
}

TEST(Corpus, finds_a_paragraph_by_its_exact_citation) {
    const Clause* k = shipped().find("§ 1926.1053(b)(1)");
    ASSERT_NE(k, nullptr);
    EXPECT_EQ(k->citation, "1926.1053(b)(1)");
    EXPECT_EQ(k->section_title, "Ladders.");
    EXPECT_NE(k->text.find("3 feet"), std::string::npos);
    EXPECT_EQ(shipped().find("1926.1053(b)(99)"), nullptr);
}

TEST(Corpus, keeps_parent_headings_as_context) {
    const Clause* gfci = shipped().find("1926.404(b)(1)(ii)");
    ASSERT_NE(gfci, nullptr);
    EXPECT_EQ(gfci->heading, "Ground-fault circuit interrupters.");
    EXPECT_NE(gfci->context.find("Ground-fault protection"), std::string::npos);
    EXPECT_NE(gfci->displayText().find("§ 1926.404(b)(1)(ii) Wiring design and protection."), std::string::npos);
}

TEST(Corpus, section_and_prefix_lookups_return_all_paragraphs_below) {
    const auto housekeeping = shipped().findUnder("1926.25");
    ASSERT_EQ(housekeeping.size(), 3u);
    EXPECT_EQ(housekeeping[0]->citation, "1926.25(a)");
    EXPECT_EQ(housekeeping[2]->citation, "1926.25(c)");
    const auto use = shipped().findUnder("1926.1053(b)");
    EXPECT_GE(use.size(), 22u);
    for (const Clause* c : use) EXPECT_EQ(c->citation.rfind("1926.1053(b)", 0), 0u) << c->citation;
    // "1926.1053(b)(1)" must not pull in (b)(10)..(b)(19).
    EXPECT_EQ(shipped().findUnder("1926.1053(b)(1)").size(), 1u);
}

TEST(Corpus, resolve_gives_the_first_paragraph_of_a_section_cited_as_a_whole) {
    const Clause* c = shipped().resolve("1926.501");
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->citation, "1926.501(b)(1)");
    EXPECT_EQ(shipped().resolve("1926.999"), nullptr);
}

TEST(Corpus, sections_that_are_text_only_are_one_clause) {
    const Clause* c = shipped().find("1926.26");
    ASSERT_NE(c, nullptr);
    EXPECT_NE(c->text.find("lighted"), std::string::npos);
}

TEST(Corpus, fingerprint_changes_when_a_site_policy_changes) {
    const fs::path d = tempDir("fp");
    write(d / "site-policies" / "a.md", "##### § SITE-1 Rules. #####\n\n(a) Hard hats at all times.\n");
    const std::string before = Corpus::loadDirectory(d).fingerprint();
    EXPECT_EQ(before, Corpus::loadDirectory(d).fingerprint());
    write(d / "site-policies" / "a.md", "##### § SITE-1 Rules. #####\n\n(a) Hard hats and vests at all times.\n");
    EXPECT_NE(before, Corpus::loadDirectory(d).fingerprint());
    fs::remove_all(d);
}

TEST(Corpus, a_citation_defined_in_two_files_is_an_error_naming_both) {
    const fs::path d = tempDir("dup");
    write(d / "site-policies" / "a.md", "##### § SITE-1 Rules. #####\n\n(a) One.\n");
    write(d / "site-policies" / "b.md", "##### § SITE-1 Other. #####\n\n(a) Two.\n");
    try {
        Corpus::loadDirectory(d);
        FAIL() << "expected CorpusError";
    } catch (const CorpusError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("SITE-1(a)"), std::string::npos) << what;
        EXPECT_NE(what.find("a.md"), std::string::npos) << what;
    }
    fs::remove_all(d);
}

TEST(Corpus, a_folder_without_regulations_is_an_error_that_says_what_to_do) {
    const fs::path d = tempDir("empty");
    try {
        Corpus::loadDirectory(d);
        FAIL() << "expected CorpusError";
    } catch (const CorpusError& e) {
        EXPECT_NE(std::string(e.what()).find("SITEWALK_DATA_DIR"), std::string::npos) << e.what();
    }
    fs::remove_all(d);
}

TEST(Corpus, the_readme_of_site_policies_is_not_indexed) {
    for (const auto& c : shipped().clauses()) EXPECT_NE(c.file, "README.md");
}
