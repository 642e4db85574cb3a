#include "ai/retrieval/query_set.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ai/retrieval/citation.hpp"

namespace sitewalk::ai::retrieval {

std::vector<LabelledQuery> loadQuerySet(const std::filesystem::path& json_file) {
    std::ifstream in(json_file);
    if (!in) throw CorpusError("Cannot read the query set " + json_file.string() + ".");
    std::stringstream text;
    text << in.rdbuf();
    const auto j = nlohmann::json::parse(text.str(), nullptr, false);
    if (j.is_discarded() || !j.contains("queries") || !j["queries"].is_array())
        throw CorpusError("The query set " + json_file.string() + " is not JSON with a \"queries\" array.");
    std::vector<LabelledQuery> out;
    for (const auto& q : j["queries"]) {
        LabelledQuery lq;
        lq.id = q.value("id", "");
        lq.text = q.value("text", "");
        lq.source = q.value("source", "own");
        if (q.contains("relevant") && q["relevant"].is_array())
            for (const auto& r : q["relevant"])
                if (r.is_string()) {
                    // "A|B": either alternative satisfies this reference.
                    std::string joined;
                    std::stringstream alts(r.get<std::string>());
                    for (std::string alt; std::getline(alts, alt, '|');)
                        if (auto norm = normalizeCitation(alt)) joined += (joined.empty() ? "" : "|") + *norm;
                    if (!joined.empty()) lq.relevant.push_back(joined);
                }
        if (lq.id.empty() || lq.text.empty() || lq.relevant.empty())
            throw CorpusError("Query set " + json_file.string() + ": each query needs \"id\", \"text\" and "
                              "\"relevant\" citations (at \"" + lq.id + "\").");
        out.push_back(std::move(lq));
    }
    return out;
}

bool satisfies(std::string_view citation, std::string_view reference) {
    std::size_t start = 0;
    for (;;) {
        const std::size_t bar = reference.find('|', start);
        if (citationUnder(citation, reference.substr(start, bar - start))) return true;
        if (bar == std::string_view::npos) return false;
        start = bar + 1;
    }
}

QuerySetScore scoreQuerySet(const Retriever& retriever, const std::vector<LabelledQuery>& queries, int k,
                            int repeats) {
    QuerySetScore score;
    score.k = k;
    std::vector<double> latencies;
    double recall_sum = 0;
    int hits = 0;
    for (const auto& q : queries) {
        QueryResult r;
        r.id = q.id;
        std::vector<RetrievalHit> top;
        double best = 1e300;
        for (int i = 0; i < std::max(1, repeats); ++i) {
            const auto t0 = std::chrono::steady_clock::now();
            top = retriever.retrieve(q.text, k);
            const auto t1 = std::chrono::steady_clock::now();
            const double ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
            latencies.push_back(ms);
            best = std::min(best, ms);
        }
        r.latency_ms = best;
        for (const auto& h : top) r.retrieved.push_back(h.clause->citation);
        int covered = 0;
        for (const auto& rel : q.relevant)
            covered += std::any_of(r.retrieved.begin(), r.retrieved.end(),
                                   [&](const std::string& c) { return satisfies(c, rel); });
        r.recall = static_cast<double>(covered) / static_cast<double>(q.relevant.size());
        recall_sum += r.recall;
        hits += covered > 0;
        score.queries.push_back(std::move(r));
    }
    if (!queries.empty()) {
        score.recall_at_k = recall_sum / static_cast<double>(queries.size());
        score.hit_rate_at_k = static_cast<double>(hits) / static_cast<double>(queries.size());
    }
    if (!latencies.empty()) {
        std::sort(latencies.begin(), latencies.end());
        score.median_latency_ms = latencies[latencies.size() / 2];
        score.p95_latency_ms = latencies[std::min(latencies.size() - 1, latencies.size() * 95 / 100)];
    }
    return score;
}

}  // namespace sitewalk::ai::retrieval
