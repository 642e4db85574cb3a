// The shipped labelled query set: well formed, every reference exists, and BM25 meets its goal.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <unistd.h>

#include "ai/retrieval/query_set.hpp"

using namespace sitewalk::ai::retrieval;
namespace fs = std::filesystem;

namespace {
const fs::path kRegulations = fs::path(SITEWALK_SOURCE_DIR) / "regulations";
}

TEST(QuerySet, has_the_papers_table_1_and_at_least_sixty_queries_with_unique_ids) {
    const auto q = loadQuerySet(kRegulations / "queries" / "hazard_queries.json");
    EXPECT_GE(q.size(), 60u);
    std::set<std::string> ids;
    int table1 = 0;
    for (const auto& x : q) {
        EXPECT_TRUE(ids.insert(x.id).second) << "duplicate id " << x.id;
        table1 += x.source == "table1";
    }
    EXPECT_EQ(table1, 20);
}

TEST(QuerySet, every_reference_names_clauses_that_exist_in_the_corpus) {
    const Corpus corpus = Corpus::loadDirectory(kRegulations);
    auto all = loadQuerySet(kRegulations / "queries" / "hazard_queries.json");
    const auto heldout = loadQuerySet(kRegulations / "queries" / "hazard_queries_heldout.json");
    EXPECT_GE(heldout.size(), 20u);
    all.insert(all.end(), heldout.begin(), heldout.end());
    const auto heldout_v2 = loadQuerySet(kRegulations / "queries" / "hazard_queries_heldout_v2.json");
    EXPECT_GE(heldout_v2.size(), 40u);
    all.insert(all.end(), heldout_v2.begin(), heldout_v2.end());
    const auto heldout_v3 = loadQuerySet(kRegulations / "queries" / "hazard_queries_heldout_v3.json");
    EXPECT_GE(heldout_v3.size(), 50u);
    all.insert(all.end(), heldout_v3.begin(), heldout_v3.end());
    const auto table1 = loadQuerySet(kRegulations / "queries" / "hazard_queries_table1.json");
    all.insert(all.end(), table1.begin(), table1.end());
    for (const auto& q : all) {
        for (const auto& ref : q.relevant) {
            std::size_t start = 0;
            for (;;) {
                const std::size_t bar = ref.find('|', start);
                const std::string alt = ref.substr(start, bar - start);
                EXPECT_NE(corpus.resolve(alt), nullptr) << q.id << ": " << alt;
                if (bar == std::string::npos) break;
                start = bar + 1;
            }
        }
    }
}

TEST(QuerySet, bm25_reaches_ninety_percent_recall_at_five) {
    const Corpus corpus = Corpus::loadDirectory(kRegulations);
    const Bm25Index index(corpus);
    const Retriever retriever(index);
    const auto q = loadQuerySet(kRegulations / "queries" / "hazard_queries.json");
    const auto score = scoreQuerySet(retriever, q, 5);
    EXPECT_GE(score.recall_at_k, 0.90);
    EXPECT_EQ(score.queries.size(), q.size());
}

TEST(QuerySet, satisfies_accepts_any_alternative_and_paragraphs_below_it) {
    EXPECT_TRUE(satisfies("1926.1053(b)(8)", "1926.1053"));
    EXPECT_TRUE(satisfies("1926.250(a)(3)", "1926.602(c)(1)|1926.250(a)(3)"));
    EXPECT_FALSE(satisfies("1926.250(a)(1)", "1926.602(c)(1)|1926.250(a)(3)"));
}

TEST(QuerySet, recall_counts_each_reference_of_a_query) {
    Corpus c;
    c.addMarkdown("##### § 1926.1 T. #####\n\n(a) Ladders secured.\n\n(b) Hard hats worn.\n", "osha-1926", "t.md");
    const Bm25Index idx(c);
    const Retriever r(idx);
    const std::vector<LabelledQuery> q{{"q1", "ladders secured", {"1926.1(a)", "1926.9(z)"}, "own"}};
    const auto score = scoreQuerySet(r, q, 5);
    EXPECT_DOUBLE_EQ(score.recall_at_k, 0.5);
    EXPECT_DOUBLE_EQ(score.hit_rate_at_k, 1.0);
}

TEST(QuerySet, a_malformed_file_is_an_error) {
    const fs::path f = fs::temp_directory_path() / ("sitewalk_bad_queries_" + std::to_string(::getpid()) + ".json");
    {
        std::ofstream(f) << "{\"queries\": [{\"id\": \"x\", \"text\": \"\"}]}";
    }
    EXPECT_THROW(loadQuerySet(f), CorpusError);
    fs::remove(f);
}
