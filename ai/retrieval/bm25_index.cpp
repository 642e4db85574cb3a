#include "ai/retrieval/bm25_index.hpp"

#include <algorithm>
#include <cmath>

namespace sitewalk::ai::retrieval {

Bm25Index::Bm25Index(const Corpus& corpus, Bm25Config config)
    : corpus_(corpus), config_(config), tokenizer_(config.tokenizer) {
    const auto& clauses = corpus_.clauses();
    doc_len_.resize(clauses.size(), 0.f);
    std::unordered_map<std::string, float> tf;
    for (std::size_t d = 0; d < clauses.size(); ++d) {
        const Clause& c = clauses[d];
        tf.clear();
        float len = 0;
        auto addField = [&](const std::string& text, double weight) {
            if (weight <= 0) return;
            for (const auto& t : tokenizer_.documentTerms(text)) {
                tf[t] += static_cast<float>(weight);
                len += static_cast<float>(weight);
            }
        };
        addField(c.section_title, config_.title_weight);
        addField(c.context, config_.context_weight);
        addField(c.heading, config_.heading_weight);
        addField(c.text, 1.0);
        doc_len_[d] = len;
        for (const auto& [term, f] : tf) postings_[term].push_back({static_cast<int>(d), f});
    }
    double total = 0;
    for (float l : doc_len_) total += l;
    avg_len_ = clauses.empty() ? 1.0 : std::max(1.0, total / static_cast<double>(clauses.size()));
}

std::vector<ScoredClause> Bm25Index::search(std::string_view query, int k) const {
    std::vector<ScoredClause> out;
    const auto& clauses = corpus_.clauses();
    if (k <= 0 || clauses.empty()) return out;
    const double n = static_cast<double>(clauses.size());
    std::vector<double> score(clauses.size(), 0.0);
    std::vector<int> touched;
    for (const auto& qt : tokenizer_.queryTerms(query)) {
        auto it = postings_.find(qt.term);
        if (it == postings_.end()) continue;
        const double df = static_cast<double>(it->second.size());
        const double idf = std::log(1.0 + (n - df + 0.5) / (df + 0.5));
        for (const Posting& p : it->second) {
            const double tf = p.tf;
            const double norm = config_.k1 * (1.0 - config_.b + config_.b * doc_len_[static_cast<std::size_t>(p.doc)] / avg_len_);
            if (score[static_cast<std::size_t>(p.doc)] == 0.0) touched.push_back(p.doc);
            score[static_cast<std::size_t>(p.doc)] += qt.weight * idf * tf * (config_.k1 + 1.0) / (tf + norm);
        }
    }
    auto better = [&](int a, int b) {
        const double sa = score[static_cast<std::size_t>(a)], sb = score[static_cast<std::size_t>(b)];
        return sa != sb ? sa > sb : a < b;
    };
    const std::size_t take = std::min(static_cast<std::size_t>(k), touched.size());
    std::partial_sort(touched.begin(), touched.begin() + static_cast<long>(take), touched.end(), better);
    out.reserve(take);
    for (std::size_t i = 0; i < take; ++i)
        out.push_back({&clauses[static_cast<std::size_t>(touched[i])], score[static_cast<std::size_t>(touched[i])]});
    return out;
}

}  // namespace sitewalk::ai::retrieval
