#pragma once
// What the analysis pipeline asks of its model servers, stage by stage: a chat for a stage,
// a check that every server a stage may use has that stage's models, each model's context,
// and, with every result, which server answered it (for the call record). EndpointPool is one
// pool for every stage; StagePools gives each stage its own pool from a servers file.
//
// Threads: implementations live on the AI worker thread and are called only there; the
// callbacks run on that thread.
#include <QUrl>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ai/ollama/ollama_types.hpp"
#include "core/store/vocabulary.hpp"

namespace sitewalk::ai::serving {

using ChatId = std::uint64_t;

// The server that gave a result, as the call record names it: the endpoint without its
// password, and the digest that server lists for the model ("" when it does not say).
// Both empty for a result no server gave (cancelled while waiting, every server down).
struct ServedBy {
    std::string endpoint;
    std::string model_digest;
};

// A model a stage needs, with the capabilities its use needs (see ollama::ModelNeed).
struct StageNeed {
    core::ModelStage stage;
    ollama::ModelNeed need;
};

class ChatService {
public:
    using Done = std::function<void(const ollama::ChatResult&, const ServedBy&)>;
    virtual ~ChatService() = default;

    // `done` runs exactly once (also on cancel) unless the service is destroyed first. Tokens
    // of an attempt that failed on one server are followed by `on_restart` before another
    // server streams the answer anew.
    virtual ChatId chat(core::ModelStage stage, const ollama::ChatRequest& request, Done done,
                        std::function<void(const std::string& chunk)> on_token = {},
                        std::function<void()> on_restart = {}) = 0;
    virtual void cancel(ChatId id) = 0;
    // Every server of each stage's pool must have that stage's models with their capabilities;
    // the check's message names the server that lacks one.
    virtual void checkModels(const std::vector<StageNeed>& needs, std::function<void(const ollama::ModelCheck&)> done) = 0;
    // The smallest context any server of the stage's pool gives `model`; 0 when none says.
    virtual void contextLength(core::ModelStage stage, const std::string& model, std::function<void(int)> done) = 0;
    // Every server the service may send to (for the plain-HTTP warning).
    virtual std::vector<QUrl> endpoints() const = 0;
};

// The needs of one model merged: one check per model, with every capability and use.
std::vector<ollama::ModelNeed> mergeNeeds(const std::vector<ollama::ModelNeed>& needs);

}  // namespace sitewalk::ai::serving
