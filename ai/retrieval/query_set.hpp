#pragma once
// The labelled query set (regulations/queries/*.json): hazard descriptions written like
// VLM captions, each with the citations that apply. A retrieved clause counts as relevant
// when it equals or lies under one of them. Used by the bench and the tests.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "ai/retrieval/retriever.hpp"

namespace sitewalk::ai::retrieval {

struct LabelledQuery {
    std::string id;                      // "A1", "own-12" ...
    std::string text;
    std::vector<std::string> relevant;   // references, e.g. "1926.25(a)"; "A|B" = either
    std::string source;                  // "table1" (the paper's Table 1) | "own"
};

// True when `citation` equals or lies under the reference (or one of its '|' alternatives).
bool satisfies(std::string_view citation, std::string_view reference);

// Throws CorpusError on a malformed file.
std::vector<LabelledQuery> loadQuerySet(const std::filesystem::path& json_file);

struct QueryResult {
    std::string id;
    double recall = 0;                   // share of `relevant` covered by the top k
    std::vector<std::string> retrieved;  // citations, best first
    double latency_ms = 0;
};

struct QuerySetScore {
    int k = 5;
    double recall_at_k = 0;              // mean of per-query recall
    double hit_rate_at_k = 0;            // share of queries with at least one relevant hit
    double median_latency_ms = 0;
    double p95_latency_ms = 0;
    std::vector<QueryResult> queries;
};

// Runs every query (`repeats` times each for the latency figures).
QuerySetScore scoreQuerySet(const Retriever& retriever, const std::vector<LabelledQuery>& queries,
                            int k = 5, int repeats = 1);

}  // namespace sitewalk::ai::retrieval
