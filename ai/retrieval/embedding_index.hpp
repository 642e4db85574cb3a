#pragma once
// Dense vectors of every clause (for the optional hybrid mode), with a cache file on disk
// keyed by the model id and the corpus fingerprint: a changed corpus or model rebuilds it.
// Building calls the Embedder (blocking); searching is const and thread-safe.
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "ai/retrieval/corpus.hpp"
#include "ai/retrieval/embedder.hpp"

namespace sitewalk::ai::retrieval {

struct EmbeddingHit {
    const Clause* clause = nullptr;
    double similarity = 0;  // cosine
};

// Clauses embedded so far and in all, called once before the first batch and after each.
using BuildProgress = std::function<void(int done, int total)>;

class EmbeddingIndex {
public:
    // Embeds every clause's display text, `batch` texts per call.
    static EmbeddingIndex build(const Corpus& corpus, Embedder& embedder, int batch = 32,
                                const BuildProgress& progress = {});
    // Loads `cache_file` when it matches corpus and model, else builds and saves it there.
    // `rebuilt` (optional) tells which happened; `progress` is called only when it builds.
    // Throws EmbedError if building fails.
    static EmbeddingIndex loadOrBuild(const Corpus& corpus, Embedder& embedder,
                                      const std::filesystem::path& cache_file,
                                      bool* rebuilt = nullptr, const BuildProgress& progress = {});

    // Writes the cache file atomically (temp file + rename).
    void save(const std::filesystem::path& cache_file) const;

    // The nearest `k` clauses to a query vector.
    std::vector<EmbeddingHit> search(const std::vector<float>& query, int k) const;
    std::vector<EmbeddingHit> search(std::string_view query, Embedder& embedder, int k) const;

    const std::string& modelId() const { return model_id_; }
    std::size_t size() const { return vectors_.size(); }

private:
    EmbeddingIndex(const Corpus& corpus) : corpus_(&corpus) {}
    static bool tryLoad(const Corpus& corpus, const std::string& model_id,
                        const std::filesystem::path& file, EmbeddingIndex& out);

    const Corpus* corpus_;
    std::string model_id_;
    std::string fingerprint_;
    std::vector<std::vector<float>> vectors_;  // unit length, one per clause, corpus order
};

}  // namespace sitewalk::ai::retrieval
