#pragma once
// Several model servers behind one chat() call: each endpoint has a number of slots (the
// requests it serves at once), a request goes to the least busy healthy endpoint, and a
// request whose endpoint fails (unreachable, cut off, stalled, no first token, HTTP 5xx) goes to
// another one. A failed endpoint is left alone, then probed (GET /api/tags) with growing
// pauses until it answers again. With every endpoint down, requests wait for one to come back
// (up to `all_down_give_up_ms`); none fails before it has been tried `max_attempts` times.
// A pool of one endpoint passes every result through: the client's own retries apply.
// As a ChatService it serves every stage alike (StagePools gives each stage its own).
//
// Threads: like OllamaClient, create it on the AI worker thread and call it only there; the
// callbacks run on that thread. It owns one OllamaClient per endpoint.
#include <QObject>
#include <QString>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ai/ollama/ollama_client.hpp"
#include "ai/ollama/ollama_config.hpp"
#include "ai/ollama/ollama_types.hpp"
#include "ai/serving/chat_service.hpp"

class QTimer;

namespace sitewalk::ai::serving {

struct PoolEndpoint {
    ollama::OllamaConfig config;   // its max_in_flight is the endpoint's slot count
};

struct PoolConfig {
    std::vector<PoolEndpoint> endpoints;
    int probe_initial_ms = 1'000;   // the first probe of a failed endpoint; doubled each time
    int probe_max_ms = 30'000;
    int max_attempts = 6;           // endpoints a request may try before its failure is final
    // With every endpoint down this long, the waiting requests fail (a run must end some time).
    int all_down_give_up_ms = 5 * 60'000;
};

enum class EndpointHealth { Healthy, Down };

struct EndpointState {
    QString endpoint;               // shown without its password
    EndpointHealth health = EndpointHealth::Healthy;
    int busy = 0;
    int capacity = 1;
    int served = 0;                 // calls it answered
    int failed = 0;                 // calls that failed there and went elsewhere
    std::string last_error;
};

using PoolRequestId = ChatId;

class EndpointPool : public QObject, public ChatService {
    Q_OBJECT
public:
    explicit EndpointPool(PoolConfig config, QObject* parent = nullptr);
    ~EndpointPool() override;

    // `done` runs exactly once per request (also on cancel) unless the pool is destroyed
    // first; `served_by` is the index of the endpoint that gave this result. Tokens of an
    // attempt that fails are followed by `on_restart` before the next attempt streams anew.
    PoolRequestId chat(const ollama::ChatRequest& request,
                       std::function<void(const ollama::ChatResult&, int served_by)> done,
                       std::function<void(const std::string& chunk)> on_token = {},
                       std::function<void()> on_restart = {});
    void cancel(PoolRequestId id) override;
    void cancelAll();

    // ChatService: the stage is not looked at.
    ChatId chat(core::ModelStage stage, const ollama::ChatRequest& request, Done done,
                std::function<void(const std::string& chunk)> on_token = {},
                std::function<void()> on_restart = {}) override;
    void checkModels(const std::vector<StageNeed>& needs, std::function<void(const ollama::ModelCheck&)> done) override;
    void contextLength(core::ModelStage stage, const std::string& model, std::function<void(int)> done) override;
    std::vector<QUrl> endpoints() const override;
    // The check on every endpoint: ok when each has every model; a pool of several says
    // which server lacks what.
    void checkModels(const std::vector<ollama::ModelNeed>& needs, std::function<void(const ollama::ModelCheck&)> done);
    // The call record's name for a result of endpoint `index` (-1: none).
    ServedBy servedBy(int index, const std::string& model) const;

    int endpointCount() const { return static_cast<int>(endpoints_.size()); }
    EndpointState state(int index) const;
    ollama::OllamaClient& client(int index);
    int queued() const { return static_cast<int>(queue_.size()); }

    // Whether a failure says more about the endpoint than about the request.
    static bool endpointFault(const ollama::CallStatus& status);

signals:
    void endpointChanged(int index);

private:
    struct Call;
    struct Endpoint;
    void pump();
    int pick() const;
    void dispatch(std::shared_ptr<Call> call, int index);
    void finished(std::shared_ptr<Call> call, int index, const ollama::ChatResult& result);
    void markDown(int index, const std::string& why);
    void probe(int index);
    void giveUp();

    PoolConfig config_;
    std::vector<std::unique_ptr<Endpoint>> endpoints_;
    std::deque<std::shared_ptr<Call>> queue_;
    std::map<PoolRequestId, std::shared_ptr<Call>> calls_;
    QTimer* give_up_ = nullptr;
    PoolRequestId next_id_ = 1;
};

const char* toString(EndpointHealth health);

}  // namespace sitewalk::ai::serving
