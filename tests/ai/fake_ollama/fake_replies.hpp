#pragma once
// The fake server's default answers: plausible for SiteWalk's prompts, decided by the
// template marker in the prompt ("[template b1_caption v1]") and, for images, by a crude
// colour test: a large strongly coloured region (warm/yellow/blue/green) reads as a hazard,
// and so do the simulator's small cues (standing water on the floor, brick red: scattered on
// the floor it is debris, stacked high or raised it is a load that can strike). B3's reply
// carries the box around those pixels. Only tests know this; the product talks to the fake
// exactly as to Ollama.
#include <nlohmann/json.hpp>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace sitewalk::test {

struct FakeHazard {
    std::string category;   // falls | housekeeping | electrical | ppe | struck_by
    std::string caption;
    std::string clause;     // the clause a careful model would cite
};

// The hazard a frame "shows", if any (from the first image of the messages), and where: the
// box around the pixels that gave it away, normalised as core::ImageBox (x0, y0, x1, y1).
struct FakeSighting {
    FakeHazard hazard;
    std::array<double, 4> box{};
};
std::optional<FakeSighting> hazardInImage(const std::string& base64_image);

// The corrective action a careful model would write for a hazard citing `clause_ids` (the
// first clause it has words for decides; the category when none has): what that clause asks
// for, so the report shows an action that fits the rule, not one sentence for everything.
std::string recommendationFor(const std::vector<std::string>& clause_ids, const std::string& category);

// A finding's title as a careful model would write it: what the hazard is (from the clause
// or the category), then where ("Cord in standing water, 13.2 m ahead and 5.6 m to the left
// of the start"; the place as the report prompt words it, without its "(within ...)").
std::string titleFor(const std::vector<std::string>& clause_ids, const std::string& category, const std::string& place);

// Content (and optional thinking) for a chat request with no matching script rule.
struct FakeReply {
    std::string content;
    std::string thinking;
};
FakeReply defaultChatReply(const std::string& model, const nlohmann::json& messages);

// A deterministic unit vector for a text (bag of hashed words), `dim` long.
std::vector<float> fakeEmbedding(const std::string& text, int dim = 64);

}  // namespace sitewalk::test
