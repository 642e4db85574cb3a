#include "ai/stages/token_budget.hpp"

#include <algorithm>
#include <cmath>

#include "ai/stages/reply_parsing.hpp"

namespace sitewalk::ai::stages {

std::size_t promptChars(const ollama::ChatRequest& request) {
    std::size_t n = 0;
    for (const auto& m : request.messages) n += m.content.size();
    return n;
}

int promptImages(const ollama::ChatRequest& request) {
    int n = 0;
    for (const auto& m : request.messages) n += static_cast<int>(m.images.size());
    return n;
}

void TokenBudget::setModelContext(const std::string& model, int context_length) {
    if (context_length > 0) context_[model] = context_length;
    else context_.erase(model);
}

int TokenBudget::contextFor(const std::string& model, int num_ctx) const {
    const auto it = context_.find(model);
    if (it == context_.end()) return num_ctx;
    return num_ctx > 0 ? std::min(num_ctx, it->second) : it->second;
}

double TokenBudget::charsPerToken(const std::string& model) const {
    const auto it = chars_per_token_.find(model);
    return it == chars_per_token_.end() ? config_.prior_chars_per_token : it->second;
}

int TokenBudget::imageTokens(const std::string& model) const {
    const auto it = image_tokens_.find(model);
    return it == image_tokens_.end() ? config_.image_tokens : it->second;
}

// The text's share of the estimate: characters at the model's ratio plus the template's
// tokens per message.
static int textEstimate(const ollama::ChatRequest& request, double chars_per_token, int per_message) {
    const double text = static_cast<double>(promptChars(request)) / chars_per_token;
    return static_cast<int>(std::ceil(text)) + per_message * static_cast<int>(request.messages.size());
}

int TokenBudget::estimate(const ollama::ChatRequest& request) const {
    return textEstimate(request, charsPerToken(request.model), config_.tokens_per_message) +
           imageTokens(request.model) * promptImages(request);
}

int TokenBudget::limit(const ollama::ChatRequest& request) const {
    const int ctx = contextFor(request.model, request.options.num_ctx.value_or(0));
    return ctx - request.options.num_predict.value_or(0) - config_.margin_tokens;
}

int TokenBudget::roomToPredict(const ollama::ChatRequest& request) const {
    const int ctx = contextFor(request.model, request.options.num_ctx.value_or(0));
    return std::max(0, ctx - estimate(request) - config_.margin_tokens);
}

void TokenBudget::observe(const ollama::ChatRequest& request, const ollama::ChatResult& result) {
    if (!result.status.ok() || result.prompt_eval_count <= 0) return;
    if (const int images = promptImages(request); images > 0) {
        // What the count leaves after the text's estimate is the images' share. The text's
        // estimate errs long, so the share errs short, but never the sum: a prompt like this
        // one is estimated at least at what it measured. A cached prompt counts fewer tokens;
        // the largest share seen wins, so a cached one cannot lower it.
        const int text = textEstimate(request, charsPerToken(request.model), config_.tokens_per_message);
        const int share = static_cast<int>(std::ceil(static_cast<double>(result.prompt_eval_count - text) / images));
        if (share <= 0) return;
        auto& known = image_tokens_[request.model];
        known = std::max(known, share);
        return;
    }
    const double overhead = config_.tokens_per_message * static_cast<double>(request.messages.size());
    const double text_tokens = result.prompt_eval_count - overhead;
    const std::size_t chars = promptChars(request);
    if (chars < 200 || text_tokens <= 0) return;   // too short to say anything about the ratio
    const double measured = static_cast<double>(chars) / text_tokens;
    const double current = charsPerToken(request.model);
    // A prompt served from Ollama's cache counts only what was evaluated anew: far fewer
    // tokens than it has. Such a count says nothing about the ratio.
    if (measured > 2.5 * config_.prior_chars_per_token) return;
    const auto it = chars_per_token_.find(request.model);
    // Keep the densest text seen (the most tokens per character), less 5 %: a long report
    // prompt must not be judged by a short caption's ratio.
    const double next = measured * 0.95;
    if (it == chars_per_token_.end()) chars_per_token_[request.model] = next;
    else it->second = std::min(current, next);
}

namespace {
// True when `text`, from its first '{', leaves an object or a string open.
bool endsInsideJson(const std::string& text) {
    const auto open = text.find('{');
    if (open == std::string::npos) return false;
    int depth = 0;
    bool in_string = false, escaped = false;
    for (std::size_t i = open; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') in_string = false;
            continue;
        }
        if (c == '"') in_string = true;
        else if (c == '{' || c == '[') ++depth;
        else if (c == '}' || c == ']') --depth;
    }
    return in_string || depth > 0;
}
}  // namespace

std::string replyCut(const ollama::ChatRequest& request, const ollama::ChatResult& result, int context) {
    if (!result.status.ok()) return {};
    const int predict = request.options.num_predict.value_or(0);
    if (result.done_reason == "length")
        return "the reply was cut at " + std::to_string(result.eval_count > 0 ? result.eval_count : predict) +
               " tokens (num_predict " + std::to_string(predict) + ")";
    // Ollama fills the context by dropping the front of the prompt, and counts what it kept.
    // Only for text: with images the count also holds image tokens, which servers count in
    // their own ways (a test server may count the base64 text).
    if (context > 0 && promptImages(request) == 0 && result.prompt_eval_count > 0 &&
        result.prompt_eval_count + result.eval_count >= context)
        return "the prompt and the reply filled the model's context of " + std::to_string(context) + " tokens";
    const std::string visible = stripThinking(result.content).visible;
    if (endsInsideJson(visible)) return "the reply's JSON ends early";
    return {};
}

}  // namespace sitewalk::ai::stages
