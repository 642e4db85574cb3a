#pragma once
// How many tokens a prompt takes, per model, and whether it fits that model's context.
// Owned by AnalysisPipeline (AI worker thread); a plain value otherwise.
//
// The context is what /api/show says the model has, capped by the num_ctx the request asks
// for (Ollama runs with num_ctx and never beyond what the model was trained for); without a
// /api/show answer, the request's num_ctx. Text is counted as characters / chars_per_token,
// calibrated per model from prompt_eval_count after each text-only call, plus a few tokens
// per message for the chat template. Calibration only ever makes the estimate larger than
// what was measured: a cached prompt reports fewer tokens than it has (Ollama counts what it
// evaluated), a truncated one at most the context. Images count `image_tokens` each until a
// call with images has been measured: then each image counts what that call's count leaves
// after its text's estimate, the largest such share seen (models make a fixed number of
// tokens per image: gemma3 256, llava 576), so the estimate is never below a measured prompt.
#include <map>
#include <string>

#include "ai/ollama/ollama_types.hpp"

namespace sitewalk::ai::stages {

struct TokenBudgetConfig {
    double prior_chars_per_token = 3.0;   // before any measurement: JSON-heavy text, erring long
    int tokens_per_message = 8;           // chat-template markers around each message
    int image_tokens = 1024;              // per image before a measurement (gemma3 256, llava 576, qwen2.5-vl ~1,200 at 720p)
    int margin_tokens = 256;              // kept free besides num_predict
};

class TokenBudget {
public:
    explicit TokenBudget(TokenBudgetConfig config = {}) : config_(config) {}

    // The model's context length from /api/show (0: unknown).
    void setModelContext(const std::string& model, int context_length);
    // The context a request to `model` asking for `num_ctx` runs with.
    int contextFor(const std::string& model, int num_ctx) const;

    // The estimated prompt tokens of a request.
    int estimate(const ollama::ChatRequest& request) const;
    // The most prompt tokens the request may have: its context minus num_predict and the margin.
    int limit(const ollama::ChatRequest& request) const;
    bool fits(const ollama::ChatRequest& request) const { return estimate(request) <= limit(request); }
    // The largest num_predict with which the request still fits (0 if none).
    int roomToPredict(const ollama::ChatRequest& request) const;

    // Learns from a finished call's prompt_eval_count: the text ratio from text-only calls,
    // the tokens per image from calls with images.
    void observe(const ollama::ChatRequest& request, const ollama::ChatResult& result);
    double charsPerToken(const std::string& model) const;
    int imageTokens(const std::string& model) const;
    bool imageTokensMeasured(const std::string& model) const { return image_tokens_.count(model) > 0; }
    const TokenBudgetConfig& config() const { return config_; }

private:
    TokenBudgetConfig config_;
    std::map<std::string, int> context_;          // by model, as /api/show says
    std::map<std::string, double> chars_per_token_;
    std::map<std::string, int> image_tokens_;     // by model, once measured
};

// The characters of a request's messages (text only) and its images.
std::size_t promptChars(const ollama::ChatRequest& request);
int promptImages(const ollama::ChatRequest& request);

// Why a reply is incomplete, or "" when it is not: cut by num_predict (done_reason "length"),
// by the context (prompt and reply filled it), or a JSON object that ends early.
std::string replyCut(const ollama::ChatRequest& request, const ollama::ChatResult& result, int context);

}  // namespace sitewalk::ai::stages
