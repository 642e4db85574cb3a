// The client speaking the OpenAI-compatible protocol to the fake server (as strict as vLLM)
// over a real socket on 127.0.0.1.
#include <gtest/gtest.h>

#include <QTcpServer>
#include <memory>

#include "ai/ollama/ollama_client.hpp"
#include "ai/ollama/ollama_sync.hpp"
#include "tests/ai/fake_ollama/fake_ollama_server.hpp"
#include "tests/ai/fake_ollama/qt_test_support.hpp"

using namespace sitewalk::ai::ollama;
using sitewalk::test::Behaviour;
using sitewalk::test::FakeOllamaServer;
using sitewalk::test::FakeRule;

namespace {

class OpenAiClientTest : public ::testing::Test {
protected:
    void SetUp() override {
        sitewalk::test::ensureQtApp();
        server_ = std::make_unique<FakeOllamaServer>();
        ASSERT_TRUE(server_->listen());
        config_.endpoint = QUrl(server_->url());
        config_.protocol = Protocol::OpenAi;
        config_.backoff_initial_ms = 20;
        config_.first_token_timeout_ms = 3000;
        config_.idle_timeout_ms = 500;
    }
    OllamaClient& client() {
        if (!client_) client_ = std::make_unique<OllamaClient>(config_);
        return *client_;
    }
    static ChatRequest hello(const std::string& model = "llama3.3") {
        ChatRequest r;
        r.model = model;
        r.messages.push_back({"user", "Say hello [marker-hello]", {}});
        r.options.num_ctx = 8192;      // not sent: the engine fixes its context
        r.options.num_predict = 256;
        return r;
    }
    void rule(Behaviour b, int times = -1, std::string reply = {}, int status = 500) {
        FakeRule r;
        r.behaviour = b;
        r.times = times;
        r.reply = std::move(reply);
        r.status = status;
        server_->addRule(r);
    }
    nlohmann::json lastBody(const std::string& path) const {
        const auto seen = server_->requests();
        for (auto it = seen.rbegin(); it != seen.rend(); ++it)
            if (it->path == path) return it->body;
        return nullptr;
    }

    std::unique_ptr<FakeOllamaServer> server_;
    OllamaConfig config_;
    std::unique_ptr<OllamaClient> client_;
};

}  // namespace

TEST_F(OpenAiClientTest, streams_server_sent_events_and_joins_the_deltas_with_the_usage) {
    rule(Behaviour::Reply, -1, "one two three four five six seven eight nine ten eleven twelve thirteen");
    std::string streamed;
    std::optional<ChatResult> result;
    client().chat(hello(), [&](const ChatResult& r) { result = r; }, [&](const std::string& c) { streamed += c; });
    ASSERT_TRUE(sitewalk::test::spinUntil([&] { return result.has_value(); }));
    ASSERT_TRUE(result->status.ok()) << result->status.error;
    EXPECT_EQ(result->content, "one two three four five six seven eight nine ten eleven twelve thirteen");
    EXPECT_EQ(streamed, result->content);
    EXPECT_EQ(result->done_reason, "stop");
    EXPECT_GT(result->prompt_eval_count, 0);
    EXPECT_EQ(server_->count("/v1/chat/completions"), 1);
    EXPECT_EQ(server_->count("/api/chat"), 0);
    const auto body = lastBody("/v1/chat/completions");
    EXPECT_EQ(body["max_tokens"], 256);
    EXPECT_FALSE(body.contains("options"));
}

TEST_F(OpenAiClientTest, a_whole_reply_carries_the_schema_as_response_format_and_images_as_data_urls) {
    ChatRequest r = hello("gemma3:12b");
    r.stream = false;
    r.messages[0].images.push_back({0xFF, 0xD8, 0xFF, 0xE0, 0x00, 0x10});
    r.format = nlohmann::ordered_json::parse(R"({"type":"object","properties":{"caption":{"type":"string"}}})");
    rule(Behaviour::Reply, -1, R"({"caption":"a worker on a ladder"})");
    const ChatResult res = chatAndWait(client(), r);
    ASSERT_TRUE(res.status.ok()) << res.status.error;
    EXPECT_EQ(res.content, R"({"caption":"a worker on a ladder"})");
    const auto body = lastBody("/v1/chat/completions");
    EXPECT_EQ(body["response_format"]["type"], "json_schema");
    EXPECT_EQ(body["messages"][0]["content"][1]["image_url"]["url"], "data:image/jpeg;base64,/9j/4AAQ");
}

TEST_F(OpenAiClientTest, sends_the_key_as_a_bearer_token_and_a_wrong_one_is_refused_not_retried) {
    server_->setApiKey("sk-local-test-key");
    config_.api_key = "sk-local-test-key";
    EXPECT_TRUE(chatAndWait(client(), hello()).status.ok());
    client_.reset();
    config_.api_key = "wrong";
    const ChatResult bad = chatAndWait(client(), hello());
    EXPECT_EQ(bad.status.kind, ErrorKind::Http);
    EXPECT_EQ(bad.status.http_status, 401);
    EXPECT_EQ(bad.status.attempts, 1);
    EXPECT_EQ(bad.status.error.find("sk-local-test-key"), std::string::npos);
}

TEST_F(OpenAiClientTest, a_model_the_engine_does_not_serve_is_missing_without_ollama_advice) {
    const ChatResult res = chatAndWait(client(), hello("qwen2.5vl"));
    EXPECT_EQ(res.status.kind, ErrorKind::ModelMissing);
    EXPECT_NE(res.status.error.find("does not exist"), std::string::npos) << res.status.error;
    EXPECT_EQ(res.status.error.find("ollama pull"), std::string::npos);
}

TEST_F(OpenAiClientTest, no_server_says_so_without_telling_to_start_ollama) {
    QTcpServer probe;
    ASSERT_TRUE(probe.listen(QHostAddress::LocalHost));
    const quint16 port = probe.serverPort();
    probe.close();
    config_.endpoint = QUrl(QStringLiteral("http://127.0.0.1:%1").arg(port));
    config_.max_retries = 0;
    const ChatResult res = chatAndWait(client(), hello());
    EXPECT_EQ(res.status.kind, ErrorKind::Connection);
    EXPECT_NE(res.status.error.find("Is the model server"), std::string::npos) << res.status.error;
    EXPECT_EQ(res.status.error.find("ollama serve"), std::string::npos);
}

TEST_F(OpenAiClientTest, an_error_event_mid_stream_fails_the_call_with_the_servers_words) {
    rule(Behaviour::ErrorMidStream);
    const ChatResult res = chatAndWait(client(), hello());
    EXPECT_EQ(res.status.kind, ErrorKind::ModelError);
    EXPECT_NE(res.status.error.find("CUDA out of memory"), std::string::npos) << res.status.error;
}

TEST_F(OpenAiClientTest, a_stalled_stream_is_retried_and_a_malformed_event_is_not) {
    rule(Behaviour::Stall, 1);
    const ChatResult stalled = chatAndWait(client(), hello());
    ASSERT_TRUE(stalled.status.ok()) << stalled.status.error;
    EXPECT_EQ(stalled.status.attempts, 2);
    rule(Behaviour::Malformed, 1);
    const ChatResult bad = chatAndWait(client(), hello());
    EXPECT_EQ(bad.status.kind, ErrorKind::Malformed);
    EXPECT_EQ(bad.status.attempts, 1);
}

TEST_F(OpenAiClientTest, a_stream_cut_before_done_is_not_taken_for_a_whole_reply) {
    rule(Behaviour::Drop);
    config_.max_retries = 1;
    const ChatResult res = chatAndWait(client(), hello());
    EXPECT_FALSE(res.status.ok());
}

TEST_F(OpenAiClientTest, lists_served_models_gives_their_context_and_embeds) {
    const ModelCheck c = checkModelsAndWait(client(), std::vector<std::string>{"gemma3:12b", "qwen2.5vl"});
    ASSERT_TRUE(c.status.ok()) << c.status.error;
    ASSERT_EQ(c.missing.size(), 1u);
    EXPECT_EQ(c.missing[0], "qwen2.5vl");
    const ShowResult s = showAndWait(client(), "gemma3:12b");
    ASSERT_TRUE(s.status.ok()) << s.status.error;
    EXPECT_EQ(s.context_length, 131072);
    EXPECT_EQ(server_->count("/v1/models"), 1) << "the list the check fetched is asked for again";
    EXPECT_EQ(showAndWait(client(), "nope").status.kind, ErrorKind::ModelMissing);
    EXPECT_EQ(server_->count("/v1/models"), 2) << "a model not in the list is not looked for anew";
    // Named as the model check names it: "llama3.3" is the server's "llama3.3:latest".
    const ShowResult bare = showAndWait(client(), "llama3.3");
    ASSERT_TRUE(bare.status.ok()) << bare.status.error;
    EXPECT_GT(bare.context_length, 0);
    const EmbedResult e = embedAndWait(client(), "nomic-embed-text", {"ladder not secured", "wet cord"});
    ASSERT_TRUE(e.status.ok()) << e.status.error;
    ASSERT_EQ(e.embeddings.size(), 2u);
    EXPECT_EQ(e.embeddings[0].size(), 64u);
    EXPECT_EQ(server_->count("/api/tags") + server_->count("/api/show") + server_->count("/api/embed"), 0);
}
