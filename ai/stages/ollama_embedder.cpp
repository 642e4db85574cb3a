#include "ai/stages/ollama_embedder.hpp"

#include "ai/ollama/ollama_sync.hpp"

namespace sitewalk::ai::stages {

std::string OllamaEmbedder::modelId() const {
    const std::string digest = client_.digestOf(model_);
    return digest.empty() ? model_ : model_ + "@" + digest;
}

std::vector<std::vector<float>> OllamaEmbedder::embed(const std::vector<std::string>& texts) {
    const ollama::EmbedResult r = ollama::embedAndWait(client_, model_, texts);
    if (!r.status.ok()) throw retrieval::EmbedError(r.status.error);
    if (r.embeddings.size() != texts.size())
        throw retrieval::EmbedError("Ollama returned " + std::to_string(r.embeddings.size()) + " embeddings for " +
                                    std::to_string(texts.size()) + " texts.");
    return r.embeddings;
}

}  // namespace sitewalk::ai::stages
