#include <gtest/gtest.h>

#include "ai/retrieval/citation.hpp"

#include "ai/retrieval/bm25_index.hpp"
#include "ai/retrieval/rank_fusion.hpp"
#include "ai/retrieval/retriever.hpp"

using namespace sitewalk::ai::retrieval;

namespace {

Corpus smallCorpus() {
    Corpus c;
    c.addMarkdown("##### § 1926.1 Ladders. #####\n\n"
                  "(a) Portable ladders shall be secured against displacement.\n\n"
                  "(b) The top step of a stepladder shall not be used as a step.\n\n"
                  "##### § 1926.2 Housekeeping. #####\n\n"
                  "(a) Debris shall be kept cleared from passageways and stairs.\n\n"
                  "(b) Containers with covers shall be provided for oily rags.\n\n"
                  "##### § 1926.3 Electrical. #####\n\n"
                  "(a) Receptacle outlets shall have ground-fault circuit interrupters for personnel protection.\n",
                  "osha-1926", "small.md");
    return c;
}

}  // namespace

TEST(Bm25Index, ranks_the_clause_that_shares_the_query_words_first) {
    const Corpus c = smallCorpus();
    const Bm25Index idx(c);
    const auto hits = idx.search("debris left in the passageway", 3);
    ASSERT_FALSE(hits.empty());
    EXPECT_EQ(hits[0].clause->citation, "1926.2(a)");
    for (std::size_t i = 1; i < hits.size(); ++i) EXPECT_LE(hits[i].score, hits[i - 1].score);
}

TEST(Bm25Index, uses_synonyms_to_bridge_caption_and_regulation_words) {
    const Corpus c = smallCorpus();
    const Bm25Index idx(c);
    const auto hits = idx.search("no GFCI on the outlet", 1);
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_EQ(hits[0].clause->citation, "1926.3(a)");
}

TEST(Bm25Index, section_title_words_count) {
    const Corpus c = smallCorpus();
    const Bm25Index idx(c);
    const auto hits = idx.search("housekeeping", 5);
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_EQ(hits[0].clause->section, "1926.2");
    EXPECT_EQ(hits[1].clause->section, "1926.2");
}

TEST(Bm25Index, a_query_sharing_no_word_retrieves_nothing_and_k_limits_the_list) {
    const Corpus c = smallCorpus();
    const Bm25Index idx(c);
    EXPECT_TRUE(idx.search("zebra xylophone", 5).empty());
    EXPECT_TRUE(idx.search("", 5).empty());
    EXPECT_TRUE(idx.search("shall be the", 5).empty());  // stop words only
    EXPECT_EQ(idx.search("debris stepladder receptacle covers", 2).size(), 2u);
    EXPECT_TRUE(idx.search("ladders", 0).empty());
}

TEST(Bm25Index, a_rare_word_outweighs_a_common_one) {
    const Corpus c = smallCorpus();
    const Bm25Index idx(c);
    // "ladders" is in both clauses of 1926.1 (title and text of (a)), "stepladder" only in (b).
    const auto hits = idx.search("ladders stepladder", 1);
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_EQ(hits[0].clause->citation, "1926.1(b)");
}

TEST(Bm25Index, a_clause_gains_from_the_words_of_its_paragraph) {
    // Two one-line items say the same about "cords"; only (a)(1)'s paragraph is about water.
    Corpus c;
    c.addMarkdown("##### § 1926.9 Wiring. #####\n\n"
                  "(a) *Temporary.* (1) Temporary wiring in wet places is protected.\n\n"
                  "(i) Cords are kept off the floor.\n\n(ii) Water is kept out of boxes.\n\n"
                  "(b) *Fixed.* (1) Fixed wiring is in conduit.\n\n(i) Cords are not fixed wiring.\n",
                  "osha-1926", "wiring.md");
    Bm25Config plain;
    plain.tokenizer.synonyms = false;
    plain.paragraph_weight = 0;
    const Bm25Index alone(c, plain);
    const auto without = alone.search("cords in standing water", 5);
    plain.paragraph_weight = 0.3;
    const Bm25Index joined(c, plain);
    const auto with = joined.search("cords in standing water", 5);
    auto scoreOf = [](const std::vector<ScoredClause>& hits, const std::string& citation) {
        for (const auto& h : hits)
            if (h.clause->citation == citation) return h.score;
        return 0.0;
    };
    ASSERT_GT(scoreOf(without, "1926.9(a)(1)(i)"), 0.0);
    EXPECT_GT(scoreOf(with, "1926.9(a)(1)(i)"), scoreOf(with, "1926.9(b)(1)(i)"));
    EXPECT_GT(scoreOf(with, "1926.9(a)(1)(i)") - scoreOf(without, "1926.9(a)(1)(i)"),
              scoreOf(with, "1926.9(b)(1)(i)") - scoreOf(without, "1926.9(b)(1)(i)"));
    // A clause that shares no word with the query stays out, whatever its paragraph says.
    EXPECT_EQ(scoreOf(with, "1926.9(b)(1)"), 0.0);
}

TEST(Bm25Index, a_compound_word_finds_the_corpus_spelling_of_it) {
    Corpus c;
    c.addMarkdown("##### § 1926.8 Edges. #####\n\n(a) A guardrail is installed at the edge.\n\n"
                  "(b) Employees using jack-hammers wear insulated gloves.\n\n(c) Floors are swept.\n",
                  "osha-1926", "edges.md");
    Bm25Config plain;
    plain.tokenizer.synonyms = false;
    const Bm25Index idx(c, plain);
    auto first = [&](const char* q) {
        const auto hits = idx.search(q, 1);
        return hits.empty() ? std::string() : hits[0].clause->citation;
    };
    EXPECT_EQ(first("guard rail missing"), "1926.8(a)");
    EXPECT_EQ(first("jackhammer"), "1926.8(b)");
    plain.compounds = false;
    const Bm25Index off(c, plain);
    EXPECT_TRUE(off.search("jackhammer", 1).empty());
    EXPECT_TRUE(off.search("guard rail", 1).empty());
}

TEST(RankFusion, scores_are_the_sum_of_reciprocal_ranks) {
    const auto fused = reciprocalRankFusion({{"a", "b", "c"}, {"c", "a"}}, 60.0);
    ASSERT_EQ(fused.size(), 3u);
    EXPECT_EQ(fused[0].id, "a");
    EXPECT_DOUBLE_EQ(fused[0].score, 1.0 / 61 + 1.0 / 62);
    EXPECT_EQ(fused[1].id, "c");
    EXPECT_DOUBLE_EQ(fused[1].score, 1.0 / 63 + 1.0 / 61);
    EXPECT_EQ(fused[2].id, "b");
    EXPECT_EQ(fused[2].ranks, (std::vector<int>{2, 0}));
}

TEST(RankFusion, an_item_in_both_lists_beats_one_that_tops_a_single_list) {
    const auto fused = reciprocalRankFusion({{"x", "both"}, {"y", "both"}}, 60.0);
    EXPECT_EQ(fused[0].id, "both");
}

TEST(Retriever, keeps_at_most_the_configured_site_policy_clauses_while_osha_clauses_match) {
    Corpus c = smallCorpus();
    c.addMarkdown("##### § 1926.4 Stairs. #####\n\n(a) Stairs shall be free of debris.\n", "osha-1926", "stairs.md");
    c.addMarkdown("##### § SITE-1 Site. #####\n\n(a) Debris on stairs is cleared daily.\n\n"
                  "(b) Stairs debris goes in the skip.\n\n(c) Debris never blocks stairs.\n",
                  "site-policies", "site.md");
    Bm25Config plain;
    plain.tokenizer.synonyms = false;
    const Bm25Index idx(c, plain);
    auto count = [](const std::vector<RetrievalHit>& hits) {
        int site = 0;
        for (const auto& h : hits) site += h.clause->source == "site-policies";
        return site;
    };
    RetrieverConfig unlimited;
    unlimited.max_site_policies = 0;
    EXPECT_EQ(count(Retriever(idx, unlimited).retrieve("debris on the stairs", 4)), 3);
    RetrieverConfig two;
    two.max_site_policies = 2;
    const auto hits = Retriever(idx, two).retrieve("debris on the stairs", 4);
    ASSERT_EQ(hits.size(), 4u);
    EXPECT_EQ(count(hits), 2);
    for (std::size_t i = 1; i < hits.size(); ++i) EXPECT_LE(hits[i].score, hits[i - 1].score);
}

TEST(Retriever, takes_one_item_of_a_paragraph_while_other_paragraphs_match) {
    Corpus c;
    c.addMarkdown("##### § 1926.9 Cords. #####\n\n(a) *Cords.* (1) Cords in water are kept out of it.\n\n"
                  "(i) Cords in water are lifted.\n\n(ii) Cords in water are unplugged.\n\n"
                  "(2) Water near cords is wiped.\n",
                  "osha-1926", "cords.md");
    Bm25Config plain;
    plain.tokenizer.synonyms = false;
    const Bm25Index idx(c, plain);
    RetrieverConfig unlimited;
    unlimited.max_per_paragraph = 0;
    const auto all = Retriever(idx, unlimited).retrieve("cords in water", 2);
    ASSERT_EQ(all.size(), 2u);
    EXPECT_EQ(paragraphOf(all[0].clause->citation, 2), "1926.9(a)(1)");
    EXPECT_EQ(paragraphOf(all[1].clause->citation, 2), "1926.9(a)(1)");
    // The default keeps the best item of (a)(1) and then the other paragraph, (a)(2).
    const auto hits = Retriever(idx).retrieve("cords in water", 2);
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_EQ(paragraphOf(hits[0].clause->citation, 2), "1926.9(a)(1)");
    EXPECT_EQ(hits[1].clause->citation, "1926.9(a)(2)");
    // Fewer paragraphs than wanted: the rest is filled from the held items, best first.
    EXPECT_EQ(Retriever(idx).retrieve("cords in water", 4).size(), 4u);
}

TEST(Retriever, record_holds_the_query_mode_and_ranked_citations) {
    const Corpus c = smallCorpus();
    const Bm25Index idx(c);
    const Retriever r(idx);
    const auto hits = r.retrieve("stepladder top step", 2);
    const auto rec = r.toRecord("stepladder top step", hits);
    EXPECT_EQ(rec.mode, sitewalk::core::RetrievalMode::Bm25);
    EXPECT_EQ(rec.query, "stepladder top step");
    ASSERT_EQ(rec.clauses.size(), hits.size());
    EXPECT_EQ(rec.clauses[0].clause_id, "1926.1(b)");
    EXPECT_DOUBLE_EQ(rec.clauses[0].score, hits[0].score);
}
