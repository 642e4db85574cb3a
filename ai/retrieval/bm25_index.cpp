#include "ai/retrieval/bm25_index.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <unordered_set>

#include "ai/retrieval/citation.hpp"

namespace sitewalk::ai::retrieval {

void Bm25Index::Level::finish() {
    double total = 0;
    for (float l : len) total += l;
    avg_len = len.empty() ? 1.0 : std::max(1.0, total / static_cast<double>(len.size()));
}

std::vector<double> Bm25Index::Level::score(const std::vector<WeightedTerm>& terms, double k1, double b) const {
    std::vector<double> out(len.size(), 0.0);
    const double n = static_cast<double>(len.size());
    for (const auto& qt : terms) {
        auto it = postings.find(qt.term);
        if (it == postings.end()) continue;
        const double df = static_cast<double>(it->second.size());
        const double idf = std::log(1.0 + (n - df + 0.5) / (df + 0.5));
        for (const Posting& p : it->second) {
            const double tf = p.tf;
            const double norm = k1 * (1.0 - b + b * len[static_cast<std::size_t>(p.doc)] / avg_len);
            out[static_cast<std::size_t>(p.doc)] += qt.weight * idf * tf * (k1 + 1.0) / (tf + norm);
        }
    }
    return out;
}

Bm25Index::Bm25Index(const Corpus& corpus, Bm25Config config)
    : corpus_(corpus), config_(config), tokenizer_(config.tokenizer) {
    const auto& clauses = corpus_.clauses();
    std::unordered_map<std::string, int> paragraph_id;
    std::vector<std::unordered_map<std::string, float>> paragraph_tf;
    std::unordered_map<std::string, float> tf;
    paragraph_of_.reserve(clauses.size());
    for (std::size_t d = 0; d < clauses.size(); ++d) {
        const Clause& c = clauses[d];
        const auto [pit, fresh] =
            paragraph_id.emplace(paragraphOf(c.citation, 2), static_cast<int>(paragraph_tf.size()));
        if (fresh) paragraph_tf.emplace_back();
        paragraph_of_.push_back(pit->second);
        auto& ptf = paragraph_tf[static_cast<std::size_t>(pit->second)];
        tf.clear();
        float len = 0;
        // `own`: the clause's own words, which its paragraph holds once (the title and the
        // lead-ins are shared by its clauses and would only lengthen it).
        auto addField = [&](const std::string& text, double weight, bool own) {
            if (weight <= 0) return;
            for (const auto& t : tokenizer_.documentTerms(text)) {
                tf[t] += static_cast<float>(weight);
                len += static_cast<float>(weight);
                if (own) ptf[t] += 1.f;
            }
        };
        addField(c.section_title, config_.title_weight, false);
        addField(c.context, config_.context_weight, false);
        addField(c.heading, config_.heading_weight, true);
        addField(c.text, 1.0, true);
        clauses_.len.push_back(len);
        for (const auto& [term, f] : tf) clauses_.postings[term].push_back({static_cast<int>(d), f});
    }
    clauses_.finish();
    for (std::size_t p = 0; p < paragraph_tf.size(); ++p) {
        float len = 0;
        for (const auto& [term, f] : paragraph_tf[p]) {
            paragraphs_.postings[term].push_back({static_cast<int>(p), f});
            len += f;
        }
        paragraphs_.len.push_back(len);
    }
    paragraphs_.finish();
}

std::vector<WeightedTerm> Bm25Index::queryTerms(std::string_view query) const {
    auto terms = tokenizer_.queryTerms(query);
    if (!config_.compounds) return terms;
    std::unordered_set<std::string> have;
    for (const auto& t : terms) have.insert(t.term);
    auto add = [&](const std::string& t) {
        if (have.insert(t).second) terms.push_back({t, 1.0});
    };
    const auto words = tokenizer_.documentTerms(query);
    auto alpha = [](const std::string& w) { return !w.empty() && std::isalpha(static_cast<unsigned char>(w[0])); };
    for (std::size_t i = 0; i < words.size(); ++i) {
        const std::string& w = words[i];
        if (!alpha(w)) continue;
        // Two words the corpus writes as one: "guard rail" -> "guardrail".
        if (i + 1 < words.size() && alpha(words[i + 1])) {
            const std::string joined = Tokenizer::stem(w + words[i + 1]);
            if (known(joined)) add(joined);
        }
        // One word the corpus writes as two: "jackhammer" -> "jack", "hammer".
        if (known(w)) continue;
        for (std::size_t cut = 3; cut + 3 <= w.size(); ++cut) {
            const std::string a = Tokenizer::stem(w.substr(0, cut)), b = Tokenizer::stem(w.substr(cut));
            if (known(a) && known(b)) {
                add(a);
                add(b);
                break;
            }
        }
    }
    return terms;
}

std::vector<ScoredClause> Bm25Index::search(std::string_view query, int k) const {
    std::vector<ScoredClause> out;
    const auto& clauses = corpus_.clauses();
    if (k <= 0 || clauses.empty()) return out;
    const auto terms = queryTerms(query);
    std::vector<double> score = clauses_.score(terms, config_.k1, config_.b);
    std::vector<double> paragraph;
    if (config_.paragraph_weight > 0) paragraph = paragraphs_.score(terms, config_.k1, config_.b);
    std::vector<int> touched;
    for (std::size_t d = 0; d < clauses.size(); ++d) {
        if (score[d] <= 0.0) continue;  // a clause must share a term with the query itself
        if (!paragraph.empty())
            score[d] += config_.paragraph_weight * paragraph[static_cast<std::size_t>(paragraph_of_[d])];
        touched.push_back(static_cast<int>(d));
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
