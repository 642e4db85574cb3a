#pragma once
// Text -> index terms for BM25: lower-case words, stop words dropped, a light suffix
// stemmer, and construction-site synonyms ("hard hat" also yields the terms of
// "head protection"). Plain class; const methods are safe from any thread.
#include <string>
#include <string_view>
#include <vector>

namespace sitewalk::ai::retrieval {

struct TokenizerConfig {
    bool stem = true;
    bool synonyms = true;       // expand construction phrases to their regulation wording
    bool drop_stop_words = true;
    double synonym_weight = 0.6;  // weight of a term that only a synonym brought in
};

struct WeightedTerm {
    std::string term;
    double weight = 1.0;
};

class Tokenizer {
public:
    explicit Tokenizer(TokenizerConfig config = {});

    // Terms of a document (a clause): stemmed words, no synonym expansion.
    std::vector<std::string> documentTerms(std::string_view text) const;
    // Terms of a query, each once: its stemmed words (weight 1 per occurrence) plus the
    // terms of the regulation wording of every synonym phrase it contains.
    std::vector<WeightedTerm> queryTerms(std::string_view text) const;

    // The light stemmer on one lower-case word ("ladders" -> "ladder", "secured" -> "secur").
    static std::string stem(std::string_view word);

private:
    std::vector<std::string> words(std::string_view text) const;
    TokenizerConfig config_;
};

}  // namespace sitewalk::ai::retrieval
