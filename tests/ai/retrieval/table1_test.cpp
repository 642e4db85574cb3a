// Retrieval on the paper's Table 1 hazards (regulations/queries/hazard_queries_table1.json)
// and on a few captions that once went wrong: what B2 hands the rules model.
#include <gtest/gtest.h>

#include <filesystem>

#include "ai/retrieval/query_set.hpp"

using namespace sitewalk::ai::retrieval;
namespace fs = std::filesystem;

namespace {

const fs::path kRegulations = fs::path(SITEWALK_SOURCE_DIR) / "regulations";

struct Fixture {
    Corpus corpus = Corpus::loadDirectory(kRegulations);
    Bm25Index index{corpus};
    Retriever retriever{index};
};

const Fixture& fixture() {
    static const Fixture f;
    return f;
}

// The 1-based rank of the first hit satisfying `reference` in the top k, 0 if none.
int rankOf(const std::string& query, const std::string& reference, int k) {
    const auto hits = fixture().retriever.retrieve(query, k);
    for (std::size_t i = 0; i < hits.size(); ++i)
        if (satisfies(hits[i].clause->citation, reference)) return static_cast<int>(i) + 1;
    return 0;
}

}  // namespace

TEST(Table1, has_one_query_per_hazard_of_the_paper_with_its_references) {
    const auto q = loadQuerySet(kRegulations / "queries" / "hazard_queries_table1.json");
    ASSERT_EQ(q.size(), 20u);
    EXPECT_EQ(q.front().id, "A1");
    EXPECT_EQ(q.back().id, "C8");
    for (const auto& x : q) EXPECT_EQ(x.source, "table1") << x.id;
}

TEST(Table1, every_hazards_clause_is_in_the_top_five) {
    for (const auto& q : loadQuerySet(kRegulations / "queries" / "hazard_queries_table1.json"))
        for (const auto& ref : q.relevant) EXPECT_GT(rankOf(q.text, ref, 5), 0) << q.id << ": " << ref;
}

TEST(Table1, recall_at_five_is_one) {
    const auto q = loadQuerySet(kRegulations / "queries" / "hazard_queries_table1.json");
    const auto score = scoreQuerySet(fixture().retriever, q, 5);
    EXPECT_DOUBLE_EQ(score.recall_at_k, 1.0);  // docs/BENCHMARKS.md
}

TEST(Table1, clauses_that_were_missed_are_now_in_the_top_five) {
    // C3: improvised access; a caption says which ladder or stair is missing.
    EXPECT_GT(rankOf("The machine top is reached by climbing stacked crates, not by a ladder, stair or approved platform",
                     "1926.1051(a)", 5), 0);
    EXPECT_GT(rankOf("To get up onto the elevated platform the worker climbs over crates and a bucket; there is no "
                     "ladder, stairway or ramp at the change in level.",
                     "1926.1051(a)", 5), 0);
    // C2: a person on a material lift table.
    const std::string c2 = "A worker is standing on a raised material lift table, using the hydraulic lift to elevate "
                           "himself to reach the shelf; the lift is meant for materials, not people.";
    EXPECT_GT(rankOf(c2, "1926.552(b)(1)", 5), 0);
    // B4: both of the paper's clauses for a raised, unattended forklift load.
    const std::string b4 = "Bricks on the forklift's forks with the load raised and the truck unattended";
    EXPECT_GT(rankOf(b4, "1926.600(a)(3)", 5), 0);
    EXPECT_GT(rankOf(b4, "1926.602(c)(1)", 5), 0);
    // B5/C6: the paper's clause for bricks in the aisle, 1926.602(c)(1), beside 250(a)(3).
    const std::string b5 = "Bricks stacked in the middle of the walkway: the aisle is not kept clear";
    EXPECT_GT(rankOf(b5, "1926.602(c)(1)", 5), 0);
    EXPECT_GT(rankOf(b5, "1926.250(a)(3)", 5), 0);
    // A5/B7/C8: a cord through water has both its temporary-wiring and its wet-location clause.
    const std::string b7 = "Flexible cord routed through standing water, open to damage";
    EXPECT_GT(rankOf(b7, "1926.405(a)(2)", 5), 0);
    EXPECT_GT(rankOf(b7, "1926.405(j)(1)|1926.405(j)(2)", 5), 0);
}

TEST(Table1, representative_captions_keep_their_clauses) {
    EXPECT_GT(rankOf("An orange extension cord lies on the wet concrete floor next to a puddle; it is plugged into a "
                     "plain wall outlet with no GFCI device visible.",
                     "1926.404(b)", 5), 0);
    EXPECT_GT(rankOf("A worker standing near the fall hazard sign has no hard hat and no high-visibility vest.",
                     "1926.100(a)", 5), 0);
    EXPECT_GT(rankOf("Loose bricks and broken pieces of debris are scattered across the walkway.", "1926.25(a)", 5), 0);
    EXPECT_GT(rankOf("Worker on top of a large machine (over 6 ft) with unprotected sides and edges", "1926.501(b)(1)", 5),
              0);
    EXPECT_GT(rankOf("A worker stands on the very top cap of an open stepladder, reaching up to a light fixture.",
                     "1926.1053(b)(13)", 5), 0);
    EXPECT_GT(rankOf("Bricks stacked in the middle of the walkway: the aisle is not kept clear", "1926.250(a)(3)", 5), 0);
}
