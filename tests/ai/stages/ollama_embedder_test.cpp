#include <gtest/gtest.h>

#include "ai/ollama/ollama_sync.hpp"
#include "ai/stages/ollama_embedder.hpp"
#include "tests/ai/fake_ollama/fake_ollama_server.hpp"
#include "tests/ai/fake_ollama/qt_test_support.hpp"

using namespace sitewalk;

TEST(OllamaEmbedder, embeds_through_the_server_and_names_the_model_with_its_digest) {
    test::ensureQtApp();
    test::FakeOllamaServer server;
    ASSERT_TRUE(server.listen());
    ai::ollama::OllamaConfig config;
    config.endpoint = QUrl(server.url());
    ai::ollama::OllamaClient client(config);
    ai::stages::OllamaEmbedder embedder(client);
    ai::ollama::checkModelsAndWait(client, {"nomic-embed-text"});
    EXPECT_EQ(embedder.modelId(), "nomic-embed-text@sha256:0a109f422b47");
    const auto v = embedder.embed({"ladder", "wet extension cord"});
    ASSERT_EQ(v.size(), 2u);
    EXPECT_EQ(v[0].size(), v[1].size());
    ai::stages::OllamaEmbedder missing(client, "mxbai-embed-large");
    try {
        missing.embed({"x"});
        FAIL() << "expected EmbedError";
    } catch (const ai::retrieval::EmbedError& e) {
        EXPECT_NE(std::string(e.what()).find("ollama pull mxbai-embed-large"), std::string::npos);
    }
}
