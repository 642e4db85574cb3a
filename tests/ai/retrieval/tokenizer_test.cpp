#include <gtest/gtest.h>

#include <algorithm>

#include "ai/retrieval/tokenizer.hpp"

using namespace sitewalk::ai::retrieval;

namespace {

bool hasTerm(const std::vector<WeightedTerm>& terms, const std::string& t, double* weight = nullptr) {
    auto it = std::find_if(terms.begin(), terms.end(), [&](const WeightedTerm& w) { return w.term == t; });
    if (it != terms.end() && weight) *weight = it->weight;
    return it != terms.end();
}

}  // namespace

TEST(Tokenizer, stemmer_joins_plural_and_verb_forms) {
    EXPECT_EQ(Tokenizer::stem("ladders"), Tokenizer::stem("ladder"));
    EXPECT_EQ(Tokenizer::stem("secured"), Tokenizer::stem("secure"));
    EXPECT_EQ(Tokenizer::stem("stacked"), Tokenizer::stem("stacks"));
    EXPECT_EQ(Tokenizer::stem("protection"), Tokenizer::stem("protected"));
    EXPECT_EQ(Tokenizer::stem("assemblies"), Tokenizer::stem("assembly"));
    EXPECT_EQ(Tokenizer::stem("guardrails"), "guardrail");
    EXPECT_EQ(Tokenizer::stem("gas"), "gas");  // short words are left alone
    EXPECT_EQ(Tokenizer::stem("120"), "120");
}

TEST(Tokenizer, document_terms_drop_stop_words_and_punctuation) {
    const Tokenizer t;
    const auto terms = t.documentTerms("The ladder shall be secured, and the area kept clear.");
    const std::vector<std::string> want{"ladder", Tokenizer::stem("secured"), "area", "kept", "clear"};
    EXPECT_EQ(terms, want);
}

TEST(Tokenizer, hard_hat_brings_in_the_regulation_words_for_head_protection) {
    const Tokenizer t;
    const auto q = t.queryTerms("worker without a hard hat");
    double w = 0;
    EXPECT_TRUE(hasTerm(q, "head", &w));
    EXPECT_LT(w, 1.0);  // a synonym weighs less than a word of the query
    EXPECT_TRUE(hasTerm(q, Tokenizer::stem("helmets")));
    EXPECT_TRUE(hasTerm(q, "hard", &w));
    EXPECT_DOUBLE_EQ(w, 1.0);
}

TEST(Tokenizer, abbreviations_expand_at_full_weight) {
    const Tokenizer t;
    double w = 0;
    const auto q = t.queryTerms("no GFCI on the cord");
    EXPECT_TRUE(hasTerm(q, Tokenizer::stem("interrupters"), &w));
    EXPECT_DOUBLE_EQ(w, 1.0);
    EXPECT_TRUE(hasTerm(q, Tokenizer::stem("flexible")));
    EXPECT_TRUE(hasTerm(t.queryTerms("hi-vis vest"), "visibility"));
    EXPECT_TRUE(hasTerm(t.queryTerms("bricks in the aisle"), Tokenizer::stem("materials")));
}

TEST(Tokenizer, synonyms_can_be_switched_off) {
    TokenizerConfig cfg;
    cfg.synonyms = false;
    const Tokenizer t(cfg);
    EXPECT_FALSE(hasTerm(t.queryTerms("worker without a hard hat"), "head"));
}

TEST(Tokenizer, a_repeated_query_word_weighs_more_but_is_capped) {
    const Tokenizer t;
    double w = 0;
    ASSERT_TRUE(hasTerm(t.queryTerms("ladder ladder ladder ladder"), "ladder", &w));
    EXPECT_DOUBLE_EQ(w, 2.0);
}
