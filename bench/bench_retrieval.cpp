// sitewalk-bench retrieval [--json] [--queries FILE] [--k 5]: recall@k of BM25 retrieval on
// the labelled hazard query set (regulations/queries/) and the latency per query; without
// --queries also on the Table 1 set and the three held-out sets.
#include <QCommandLineParser>
#include <QCoreApplication>
#include <chrono>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "ai/retrieval/query_set.hpp"
#include "bench/bench.hpp"
#include "bench/bench_text.hpp"
#include "core/types/data_paths.hpp"

namespace sitewalk::bench {

int benchRetrieval(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(tr("Recall@k and latency of regulation retrieval on the labelled query set."));
    p.addHelpOption();
    p.addOption({"json", tr("Print JSON.")});
    p.addOption({"queries", tr("The query set (default regulations/queries/hazard_queries.json)."), "FILE"});
    p.addOption({"k", tr("Clauses retrieved per query (default 5)."), "N", "5"});
    p.addOption({"repeats", tr("Runs of each query for the latency figures (default 50)."), "N", "50"});
    if (const auto rc = readOptions(p, "retrieval", args)) return *rc;
    const int k = std::max(1, p.value("k").toInt());
    const int repeats = std::max(1, p.value("repeats").toInt());
    try {
        using namespace ai::retrieval;
        const auto t0 = std::chrono::steady_clock::now();
        const Corpus corpus = Corpus::loadDefault();
        const Bm25Index index(corpus);
        const auto t1 = std::chrono::steady_clock::now();
        const Retriever retriever(index);
        const auto file = p.isSet("queries") ? std::filesystem::path(p.value("queries").toStdString())
                                             : core::dataPath("regulations/queries/hazard_queries.json");
        const auto queries = loadQuerySet(file);
        const QuerySetScore score = scoreQuerySet(retriever, queries, k, repeats);

        std::map<std::string, std::pair<double, int>> by_source;
        nlohmann::json misses = nlohmann::json::array();
        for (std::size_t i = 0; i < queries.size(); ++i) {
            auto& s = by_source[queries[i].source];
            s.first += score.queries[i].recall;
            s.second += 1;
            if (score.queries[i].recall < 1.0)
                misses.push_back({{"id", queries[i].id}, {"recall", score.queries[i].recall},
                                  {"relevant", queries[i].relevant}, {"retrieved", score.queries[i].retrieved}});
        }
        const std::string key = "recall_at_" + std::to_string(k);
        nlohmann::json j{{key, score.recall_at_k},
                         {"hit_rate_at_" + std::to_string(k), score.hit_rate_at_k},
                         {"median_latency_ms", score.median_latency_ms},
                         {"p95_latency_ms", score.p95_latency_ms},
                         {"queries", queries.size()},
                         {"clauses", corpus.size()},
                         {"mode", core::toString(retriever.mode())},
                         {"index_build_ms", std::chrono::duration<double, std::milli>(t1 - t0).count()},
                         {"misses", misses}};
        for (const auto& [source, s] : by_source) j[key + "_" + source] = s.first / s.second;
        // A further set scored once per query: its recall@k under `name`, its size under
        // `count`, and its misses under `name`_misses.
        auto extraSet = [&](const char* file, const std::string& name, const std::string& count) {
            const auto path = core::dataPath(std::string("regulations/queries/") + file);
            if (p.isSet("queries") || !std::filesystem::exists(path)) return;
            const auto set = loadQuerySet(path);
            const QuerySetScore s = scoreQuerySet(retriever, set, k, 1);
            j[name] = s.recall_at_k;
            j[count] = set.size();
            nlohmann::json m = nlohmann::json::array();
            for (std::size_t i = 0; i < set.size(); ++i)
                if (s.queries[i].recall < 1.0)
                    m.push_back({{"id", set[i].id}, {"recall", s.queries[i].recall},
                                 {"relevant", set[i].relevant}, {"retrieved", s.queries[i].retrieved}});
            j[name + "_misses"] = m;
        };
        // The paper's Table 1, one query per hazard (its scene description) with the paper's
        // references; the caption-style Table 1 entries of the main set keep their figure
        // as recall_at_k_table1_captions.
        if (!p.isSet("queries") && j.contains(key + "_table1")) {
            j[key + "_table1_captions"] = j[key + "_table1"];
            j.erase(key + "_table1");
        }
        extraSet("hazard_queries_table1.json", key + "_table1", "table1_queries");
        // Queries never used for tuning: the estimate for new captions.
        extraSet("hazard_queries_heldout.json", "heldout_" + key, "heldout_queries");
        extraSet("hazard_queries_heldout_v2.json", "heldout_v2_" + key, "heldout_v2_queries");
        extraSet("hazard_queries_heldout_v3.json", "heldout_v3_" + key, "heldout_v3_queries");
        if (p.isSet("json")) {
            std::printf("%s\n", j.dump(2).c_str());
        } else {
            std::printf("%s", qPrintable(tr("Retrieval (%1) on %2 queries over %3 clauses:\n")
                                             .arg(QString::fromLatin1(core::toString(retriever.mode())))
                                             .arg(queries.size()).arg(corpus.size())));
            std::printf("  recall@%d %.3f, hit rate %.3f\n  latency median %.4f ms, p95 %.4f ms\n", k,
                        score.recall_at_k, score.hit_rate_at_k, score.median_latency_ms, score.p95_latency_ms);
            for (const auto& [source, s] : by_source)
                std::printf("  recall@%d on %s queries: %.3f (%d)\n", k, source.c_str(), s.first / s.second, s.second);
            auto line = [&](const char* what, const std::string& name, const char* count) {
                if (j.contains(name))
                    std::printf("  recall@%d on %s: %.3f (%d)\n", k, what, j[name].get<double>(), j[count].get<int>());
            };
            line("the Table 1 set", key + "_table1", "table1_queries");
            line("held-out queries", "heldout_" + key, "heldout_queries");
            line("held-out queries v2", "heldout_v2_" + key, "heldout_v2_queries");
            line("held-out queries v3", "heldout_v3_" + key, "heldout_v3_queries");
        }
        return 0;
    } catch (const ai::retrieval::CorpusError& e) {
        std::fprintf(stderr, "sitewalk-bench retrieval: %s\n", e.what());
        return 1;
    }
}

}  // namespace sitewalk::bench
