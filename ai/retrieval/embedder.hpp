#pragma once
// What the hybrid retriever needs from an embedding model. The Ollama client provides
// one (POST /api/embed with nomic-embed-text); tests provide fakes.
//
// Threads: embed() blocks the calling thread (call it on the AI worker, never the GUI).
#include <stdexcept>
#include <string>
#include <vector>

namespace sitewalk::ai::retrieval {

class EmbedError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Embedder {
public:
    virtual ~Embedder() = default;
    // Identifies the model and its version, e.g. "nomic-embed-text@<digest>": a cache
    // built with another id is rebuilt.
    virtual std::string modelId() const = 0;
    // One vector per input text, same order, all the same length. Throws EmbedError
    // (with a message a user can act on) when the model cannot be reached.
    virtual std::vector<std::vector<float>> embed(const std::vector<std::string>& texts) = 0;
};

}  // namespace sitewalk::ai::retrieval
