#include "ai/retrieval/embedding_index.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

namespace sitewalk::ai::retrieval {

namespace fs = std::filesystem;
static constexpr const char* kMagic = "SITEWALK-EMBEDDINGS 1";

static void normalise(std::vector<float>& v) {
    double n = 0;
    for (float x : v) n += static_cast<double>(x) * x;
    n = std::sqrt(n);
    if (n > 0)
        for (float& x : v) x = static_cast<float>(x / n);
}

EmbeddingIndex EmbeddingIndex::build(const Corpus& corpus, Embedder& embedder, int batch,
                                     const BuildProgress& progress) {
    EmbeddingIndex index(corpus);
    index.model_id_ = embedder.modelId();
    index.fingerprint_ = corpus.fingerprint();
    const auto& clauses = corpus.clauses();
    const std::size_t step = static_cast<std::size_t>(std::max(1, batch));
    std::size_t dim = 0;
    const int total = static_cast<int>(clauses.size());
    if (progress) progress(0, total);
    for (std::size_t i = 0; i < clauses.size(); i += step) {
        std::vector<std::string> texts;
        for (std::size_t j = i; j < std::min(clauses.size(), i + step); ++j)
            texts.push_back(clauses[j].displayText());
        auto vectors = embedder.embed(texts);
        if (vectors.size() != texts.size())
            throw EmbedError("The embedding model returned " + std::to_string(vectors.size()) + " vectors for " +
                             std::to_string(texts.size()) + " texts.");
        for (auto& v : vectors) {
            if (dim == 0) dim = v.size();
            if (v.empty() || v.size() != dim)
                throw EmbedError("The embedding model returned vectors of differing length.");
            normalise(v);
            index.vectors_.push_back(std::move(v));
        }
        if (progress) progress(static_cast<int>(index.vectors_.size()), total);
    }
    return index;
}

bool EmbeddingIndex::tryLoad(const Corpus& corpus, const std::string& model_id, const fs::path& file,
                             EmbeddingIndex& out) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return false;
    std::string magic, header;
    if (!std::getline(in, magic) || magic != kMagic || !std::getline(in, header)) return false;
    const auto h = nlohmann::json::parse(header, nullptr, false);
    if (h.is_discarded() || !h.is_object()) return false;
    if (h.value("model", "") != model_id || h.value("fingerprint", "") != corpus.fingerprint()) return false;
    const std::size_t count = h.value("count", std::size_t{0});
    const std::size_t dim = h.value("dim", std::size_t{0});
    if (count != corpus.size() || dim == 0 || dim > 65536) return false;
    out.vectors_.assign(count, std::vector<float>(dim));
    for (auto& v : out.vectors_)
        if (!in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(dim * sizeof(float))))
            return false;
    out.model_id_ = model_id;
    out.fingerprint_ = corpus.fingerprint();
    return true;
}

EmbeddingIndex EmbeddingIndex::loadOrBuild(const Corpus& corpus, Embedder& embedder, const fs::path& cache_file,
                                           bool* rebuilt, const BuildProgress& progress) {
    EmbeddingIndex cached(corpus);
    if (tryLoad(corpus, embedder.modelId(), cache_file, cached)) {
        if (rebuilt) *rebuilt = false;
        return cached;
    }
    EmbeddingIndex fresh = build(corpus, embedder, 32, progress);
    fresh.save(cache_file);
    if (rebuilt) *rebuilt = true;
    return fresh;
}

void EmbeddingIndex::save(const fs::path& cache_file) const {
    if (cache_file.has_parent_path()) fs::create_directories(cache_file.parent_path());
    const fs::path tmp = cache_file.string() + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw EmbedError("Cannot write the embedding cache " + tmp.string() + ": check the folder's permissions.");
        const std::size_t dim = vectors_.empty() ? 0 : vectors_.front().size();
        nlohmann::json h{{"model", model_id_}, {"fingerprint", fingerprint_}, {"count", vectors_.size()}, {"dim", dim}};
        out << kMagic << "\n" << h.dump() << "\n";
        for (const auto& v : vectors_)
            out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(float)));
        if (!out) throw EmbedError("Writing the embedding cache " + tmp.string() + " failed (disk full?).");
    }
    fs::rename(tmp, cache_file);
}

std::vector<EmbeddingHit> EmbeddingIndex::search(const std::vector<float>& query_in, int k) const {
    std::vector<EmbeddingHit> out;
    if (k <= 0 || vectors_.empty() || query_in.size() != vectors_.front().size()) return out;
    std::vector<float> q = query_in;
    normalise(q);
    std::vector<std::pair<double, std::size_t>> sims;
    sims.reserve(vectors_.size());
    for (std::size_t i = 0; i < vectors_.size(); ++i) {
        double s = 0;
        for (std::size_t j = 0; j < q.size(); ++j) s += static_cast<double>(q[j]) * vectors_[i][j];
        sims.emplace_back(s, i);
    }
    const std::size_t take = std::min(static_cast<std::size_t>(k), sims.size());
    std::partial_sort(sims.begin(), sims.begin() + static_cast<long>(take), sims.end(),
                      [](const auto& a, const auto& b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
    for (std::size_t i = 0; i < take; ++i) out.push_back({&corpus_->clauses()[sims[i].second], sims[i].first});
    return out;
}

std::vector<EmbeddingHit> EmbeddingIndex::search(std::string_view query, Embedder& embedder, int k) const {
    auto v = embedder.embed({std::string(query)});
    if (v.size() != 1) throw EmbedError("The embedding model returned no vector for the query.");
    return search(v.front(), k);
}

}  // namespace sitewalk::ai::retrieval
