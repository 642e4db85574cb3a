#pragma once
// Okapi BM25 over a Corpus (the embedded default: no model needed). Built once, then
// read-only: search() is const and safe from any thread. Keeps pointers into the Corpus,
// which must outlive it.
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "ai/retrieval/corpus.hpp"
#include "ai/retrieval/tokenizer.hpp"

namespace sitewalk::ai::retrieval {

struct Bm25Config {
    double k1 = 1.6;
    double b = 0.6;
    // Weights of a clause's fields in its term frequencies.
    double title_weight = 1.0;     // the section title
    double context_weight = 0.5;   // the parent paragraphs' lead-ins
    double heading_weight = 1.5;   // the paragraph's own heading
    // A clause also scores this share of the BM25 score of its whole paragraph (the first
    // two citation levels, e.g. 1926.405(a)(2), every sub-paragraph's text joined): a rule
    // split into short items is found by the words of the items around the one that matches.
    double paragraph_weight = 0.3;
    // Query words the corpus writes as one word or as two ("guard rail" and "guardrail",
    // "jackhammer" and "jack-hammers") also bring in the corpus's spelling.
    bool compounds = true;
    TokenizerConfig tokenizer;
};

struct ScoredClause {
    const Clause* clause = nullptr;
    double score = 0;
};

class Bm25Index {
public:
    explicit Bm25Index(const Corpus& corpus, Bm25Config config = {});

    // The best `k` clauses for `query`, best first; clauses sharing no term are left out.
    std::vector<ScoredClause> search(std::string_view query, int k) const;

    // The weighted terms search() scores `query` with: the tokenizer's, plus the corpus's
    // spelling of compound words (see Bm25Config::compounds).
    std::vector<WeightedTerm> queryTerms(std::string_view query) const;

    const Corpus& corpus() const { return corpus_; }

private:
    struct Posting {
        int doc;
        float tf;
    };
    // One granularity of documents: clauses, or paragraphs that join clauses.
    struct Level {
        std::unordered_map<std::string, std::vector<Posting>> postings;
        std::vector<float> len;
        double avg_len = 1.0;
        void finish();
        // BM25 of every document of this level for `terms` (one score per document).
        std::vector<double> score(const std::vector<WeightedTerm>& terms, double k1, double b) const;
    };
    bool known(const std::string& term) const { return clauses_.postings.count(term) > 0; }

    const Corpus& corpus_;
    Bm25Config config_;
    Tokenizer tokenizer_;
    Level clauses_, paragraphs_;
    std::vector<int> paragraph_of_;  // each clause's document in paragraphs_
};

}  // namespace sitewalk::ai::retrieval
