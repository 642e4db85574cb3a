#pragma once
// retrieval::Embedder over Ollama's /api/embed (e.g. nomic-embed-text), for the optional
// hybrid retrieval. embed() blocks in a local event loop: call it on the AI worker thread
// that owns `client`, never on the GUI thread.
#include "ai/ollama/ollama_client.hpp"
#include "ai/retrieval/embedder.hpp"

namespace sitewalk::ai::stages {

// The embedding model hybrid retrieval asks for unless told otherwise.
inline constexpr const char* kDefaultEmbeddingModel = "nomic-embed-text";

class OllamaEmbedder : public retrieval::Embedder {
public:
    OllamaEmbedder(ollama::OllamaClient& client, std::string model = kDefaultEmbeddingModel)
        : client_(client), model_(std::move(model)) {}
    // "<model>@<digest>" once the digest is known (after checkModels/tags), else the name.
    std::string modelId() const override;
    std::vector<std::vector<float>> embed(const std::vector<std::string>& texts) override;

private:
    ollama::OllamaClient& client_;
    std::string model_;
};

}  // namespace sitewalk::ai::stages
