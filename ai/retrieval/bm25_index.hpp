#pragma once
// Okapi BM25 over a Corpus (the embedded default: no model needed). Built once, then
// read-only: search() is const and safe from any thread. Keeps pointers into the Corpus,
// which must outlive it.
#include <string_view>
#include <unordered_map>
#include <vector>

#include "ai/retrieval/corpus.hpp"
#include "ai/retrieval/tokenizer.hpp"

namespace sitewalk::ai::retrieval {

struct Bm25Config {
    double k1 = 1.2;
    double b = 0.6;
    // Weights of a clause's fields in its term frequencies.
    double title_weight = 1.0;     // the section title
    double context_weight = 0.5;   // the parent paragraphs' lead-ins
    double heading_weight = 1.5;   // the paragraph's own heading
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

    const Corpus& corpus() const { return corpus_; }

private:
    struct Posting {
        int doc;
        float tf;
    };
    const Corpus& corpus_;
    Bm25Config config_;
    Tokenizer tokenizer_;
    std::unordered_map<std::string, std::vector<Posting>> postings_;
    std::vector<float> doc_len_;
    double avg_len_ = 0;
};

}  // namespace sitewalk::ai::retrieval
