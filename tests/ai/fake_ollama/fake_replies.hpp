#pragma once
// The fake server's default answers: plausible for SiteWalk's prompts, decided by the
// template marker in the prompt ("[template b1_caption v1]") and, for images, by a crude
// colour test: a large strongly coloured region (warm/yellow/blue/green) reads as a hazard,
// and so do the simulator's small cues (standing water on the floor, brick red). Only tests
// know this; the product talks to the fake exactly as to Ollama.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace sitewalk::test {

struct FakeHazard {
    std::string category;   // falls | housekeeping | electrical | ppe
    std::string caption;
    std::string clause;     // the clause a careful model would cite
};

// The hazard a frame "shows", if any (from the first image of the messages).
std::optional<FakeHazard> hazardInImage(const std::string& base64_image);

// Content (and optional thinking) for a chat request with no matching script rule.
struct FakeReply {
    std::string content;
    std::string thinking;
};
FakeReply defaultChatReply(const std::string& model, const nlohmann::json& messages);

// A deterministic unit vector for a text (bag of hashed words), `dim` long.
std::vector<float> fakeEmbedding(const std::string& text, int dim = 64);

}  // namespace sitewalk::test
