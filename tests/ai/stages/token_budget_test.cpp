#include "ai/stages/token_budget.hpp"

#include <gtest/gtest.h>

using namespace sitewalk::ai;
using namespace sitewalk::ai::stages;

namespace {
ollama::ChatRequest request(const std::string& model, std::size_t chars, int num_ctx = 8192, int num_predict = 1024) {
    ollama::ChatRequest r;
    r.model = model;
    r.messages.push_back({"system", std::string(chars / 2, 's'), {}});
    r.messages.push_back({"user", std::string(chars - chars / 2, 'u'), {}});
    r.options.num_ctx = num_ctx;
    r.options.num_predict = num_predict;
    return r;
}
ollama::ChatResult counted(int prompt_eval_count, const std::string& content = "{}") {
    ollama::ChatResult r;
    r.prompt_eval_count = prompt_eval_count;
    r.content = content;
    r.done_reason = "stop";
    return r;
}
}  // namespace

TEST(TokenBudget, the_context_is_the_models_capped_by_num_ctx_and_num_ctx_without_show) {
    TokenBudget b;
    EXPECT_EQ(b.contextFor("m", 16384), 16384);      // /api/show not asked or silent
    b.setModelContext("m", 8192);
    EXPECT_EQ(b.contextFor("m", 16384), 8192);       // Ollama never runs beyond the trained context
    EXPECT_EQ(b.contextFor("m", 4096), 4096);
    EXPECT_EQ(b.contextFor("other", 4096), 4096);
}

TEST(TokenBudget, a_prompt_fits_when_it_leaves_room_for_the_reply_and_the_margin) {
    TokenBudget b;   // 3 characters a token before any measurement, 8 tokens a message
    const auto r = request("m", 3000, 2048, 512);
    EXPECT_EQ(b.estimate(r), 1000 + 16);
    EXPECT_EQ(b.limit(r), 2048 - 512 - b.config().margin_tokens);
    EXPECT_TRUE(b.fits(r));
    EXPECT_FALSE(b.fits(request("m", 4000, 2048, 512)));
    EXPECT_EQ(b.roomToPredict(r), 2048 - 1016 - b.config().margin_tokens);
    auto with_image = r;
    with_image.messages.back().images.push_back({1, 2, 3});
    EXPECT_EQ(b.estimate(with_image), 1016 + b.config().image_tokens);
}

TEST(TokenBudget, prompt_eval_count_calibrates_each_model_on_its_own) {
    TokenBudget b;
    const auto r = request("llama", 9000);
    b.observe(r, counted(2016));   // 9,000 characters in 2,000 text tokens: 4.5 a token
    EXPECT_NEAR(b.charsPerToken("llama"), 4.5 * 0.95, 1e-9);
    EXPECT_EQ(b.charsPerToken("gemma"), b.config().prior_chars_per_token);
    EXPECT_LT(b.estimate(r), b.estimate(request("gemma", 9000)));
    EXPECT_GT(b.estimate(r), 2016);   // never below what was measured
    // Denser text later (more tokens per character) wins; sparser text never loosens it.
    b.observe(r, counted(3016));
    EXPECT_NEAR(b.charsPerToken("llama"), 3.0 * 0.95, 1e-9);
    b.observe(r, counted(1516));
    EXPECT_NEAR(b.charsPerToken("llama"), 3.0 * 0.95, 1e-9);
}

TEST(TokenBudget, cached_prompts_images_and_failed_calls_do_not_calibrate) {
    TokenBudget b;
    const auto r = request("m", 9000);
    b.observe(r, counted(40));       // served from the cache: only the tail was evaluated
    b.observe(r, counted(0));        // Ollama left the count out
    auto failed = counted(2016);
    failed.status.kind = ollama::ErrorKind::ModelError;
    b.observe(r, failed);
    auto with_image = r;
    with_image.messages.back().images.push_back({1, 2, 3});
    b.observe(with_image, counted(30000));
    EXPECT_EQ(b.charsPerToken("m"), b.config().prior_chars_per_token);   // images calibrate the images only
}

TEST(TokenBudget, calls_with_images_measure_each_models_tokens_per_image) {
    TokenBudget b;
    auto r = request("gemma3", 1500);
    r.messages.back().images.push_back({1, 2, 3});
    EXPECT_FALSE(b.imageTokensMeasured("gemma3"));
    EXPECT_EQ(b.estimate(r), 500 + 16 + 1024);         // the prior before any measurement
    // gemma3 makes 256 tokens per image; the text was 1500 / 4 + 8 tokens of template.
    b.observe(r, counted(375 + 8 + 256));
    EXPECT_TRUE(b.imageTokensMeasured("gemma3"));
    // The text's estimate (516) errs long, so the image's share comes out short (123), but
    // the same prompt is estimated at what it measured.
    EXPECT_EQ(b.imageTokens("gemma3"), 375 + 8 + 256 - 516);
    EXPECT_GE(b.estimate(r), 375 + 8 + 256);
    // Two images: more than one share each way.
    auto two = r;
    two.messages.back().images.push_back({4, 5, 6});
    b.observe(two, counted(375 + 8 + 512));
    EXPECT_GE(b.estimate(two), 375 + 8 + 512);
    EXPECT_GE(b.estimate(r), 375 + 8 + 256);
    // A cached prompt counts fewer tokens: it cannot lower the share.
    const int share = b.imageTokens("gemma3");
    b.observe(r, counted(100));
    EXPECT_EQ(b.imageTokens("gemma3"), share);
    // Each model on its own: llava's images are larger; another model keeps the prior.
    auto llava = r;
    llava.model = "llava";
    b.observe(llava, counted(375 + 8 + 576));
    EXPECT_GE(b.estimate(llava), 375 + 8 + 576);
    EXPECT_GT(b.imageTokens("llava"), b.imageTokens("gemma3"));
    EXPECT_EQ(b.imageTokens("qwen2.5vl"), b.config().image_tokens);
}

TEST(TokenBudget, replies_cut_by_num_predict_by_the_context_or_mid_json_are_told_apart) {
    const auto r = request("m", 3000, 4096, 512);
    auto length = counted(1000, R"({"title": "a)");
    length.done_reason = "length";
    length.eval_count = 512;
    EXPECT_NE(replyCut(r, length, 4096).find("cut at 512 tokens"), std::string::npos);
    auto full = counted(4000, R"({"title": "a"})");
    full.eval_count = 96;
    EXPECT_NE(replyCut(r, full, 4096).find("filled the model's context of 4096"), std::string::npos);
    EXPECT_NE(replyCut(r, counted(1000, "<think>x</think>{\"title\": \"a\", \"b\": [1, 2"), 4096).find("ends early"),
              std::string::npos);
    EXPECT_EQ(replyCut(r, counted(1000, R"({"title": "a {[ \" }"})"), 4096), "");
    EXPECT_EQ(replyCut(r, counted(1000, "Situation: unsafe."), 4096), "");   // not JSON at all: a repair's job
    auto failed = length;
    failed.status.kind = ollama::ErrorKind::ModelError;
    EXPECT_EQ(replyCut(r, failed, 4096), "");
}
