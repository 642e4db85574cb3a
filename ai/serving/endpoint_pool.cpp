#include "ai/serving/endpoint_pool.hpp"

#include <QLoggingCategory>
#include <QTimer>
#include <algorithm>

#include "ai/ollama/ollama_json.hpp"

Q_LOGGING_CATEGORY(lcPool, "sitewalk.ai.pool")

namespace sitewalk::ai::serving {

using ollama::CallStatus;
using ollama::ChatResult;
using ollama::ErrorKind;

const char* toString(EndpointHealth health) {
    switch (health) {
        case EndpointHealth::Healthy: return "healthy";
        case EndpointHealth::Down: return "down";
    }
    return "unknown";
}

struct EndpointPool::Call {
    PoolRequestId id = 0;
    ollama::ChatRequest request;
    std::function<void(const ChatResult&, int)> done;
    std::function<void(const std::string&)> on_token;
    std::function<void()> on_restart;
    int attempts = 0;
    int endpoint = -1;            // while in flight
    ollama::RequestId client_id = 0;
    bool streamed = false;        // tokens of the current attempt went out
    bool cancelled = false;
};

struct EndpointPool::Endpoint {
    std::unique_ptr<ollama::OllamaClient> client;
    EndpointState state;
    QTimer* probe_timer = nullptr;
    int probe_delay_ms = 0;
    bool probing = false;
};

bool EndpointPool::endpointFault(const CallStatus& s) {
    return s.kind == ErrorKind::Connection || s.kind == ErrorKind::Timeout || s.kind == ErrorKind::Stalled ||
           s.kind == ErrorKind::Interrupted || (s.kind == ErrorKind::Http && s.http_status >= 500);
}

EndpointPool::EndpointPool(PoolConfig config, QObject* parent) : QObject(parent), config_(std::move(config)) {
    config_.max_attempts = std::max(1, config_.max_attempts);
    config_.probe_initial_ms = std::max(1, config_.probe_initial_ms);
    config_.probe_max_ms = std::max(config_.probe_initial_ms, config_.probe_max_ms);
    const bool several = config_.endpoints.size() > 1;
    for (std::size_t i = 0; i < config_.endpoints.size(); ++i) {
        ollama::OllamaConfig c = config_.endpoints[i].config;
        c.max_in_flight = std::max(1, c.max_in_flight);
        // In a pool, another endpoint is a better retry than the same one after a pause.
        if (several) c.max_retries = 0;
        auto ep = std::make_unique<Endpoint>();
        ep->client = std::make_unique<ollama::OllamaClient>(c, this);
        ep->state.endpoint = ollama::displayEndpoint(c.endpoint);
        ep->state.capacity = c.max_in_flight;
        ep->probe_delay_ms = config_.probe_initial_ms;
        ep->probe_timer = new QTimer(this);
        ep->probe_timer->setSingleShot(true);
        const int index = static_cast<int>(i);
        connect(ep->probe_timer, &QTimer::timeout, this, [this, index] { probe(index); });
        endpoints_.push_back(std::move(ep));
    }
    give_up_ = new QTimer(this);
    give_up_->setSingleShot(true);
    connect(give_up_, &QTimer::timeout, this, &EndpointPool::giveUp);
}

EndpointPool::~EndpointPool() {
    // The clients go first (they are children, but their callbacks point into calls_).
    for (auto& ep : endpoints_) ep->client.reset();
}

ollama::OllamaClient& EndpointPool::client(int index) {
    return *endpoints_.at(static_cast<std::size_t>(index))->client;
}

EndpointState EndpointPool::state(int index) const { return endpoints_.at(static_cast<std::size_t>(index))->state; }

PoolRequestId EndpointPool::chat(const ollama::ChatRequest& request, std::function<void(const ChatResult&, int)> done,
                                 std::function<void(const std::string&)> on_token, std::function<void()> on_restart) {
    auto call = std::make_shared<Call>();
    call->id = next_id_++;
    call->request = request;
    call->done = std::move(done);
    call->on_token = std::move(on_token);
    call->on_restart = std::move(on_restart);
    calls_.emplace(call->id, call);
    queue_.push_back(call);
    pump();
    return call->id;
}

int EndpointPool::pick() const {
    int best = -1;
    double best_load = 0;
    for (std::size_t i = 0; i < endpoints_.size(); ++i) {
        const EndpointState& s = endpoints_[i]->state;
        if (s.health != EndpointHealth::Healthy || s.busy >= s.capacity) continue;
        const double load = static_cast<double>(s.busy) / s.capacity;
        const bool better = best < 0 || load < best_load ||
                            (load == best_load && s.served < endpoints_[static_cast<std::size_t>(best)]->state.served);
        if (better) {
            best = static_cast<int>(i);
            best_load = load;
        }
    }
    return best;
}

void EndpointPool::pump() {
    while (!queue_.empty()) {
        const int index = pick();
        if (index < 0) break;
        std::shared_ptr<Call> call = queue_.front();
        queue_.pop_front();
        dispatch(std::move(call), index);
    }
    const bool all_down = !endpoints_.empty() &&
        std::all_of(endpoints_.begin(), endpoints_.end(),
                    [](const auto& ep) { return ep->state.health == EndpointHealth::Down; });
    if (all_down && !queue_.empty()) {
        if (!give_up_->isActive()) give_up_->start(config_.all_down_give_up_ms);
    } else {
        give_up_->stop();
    }
}

void EndpointPool::dispatch(std::shared_ptr<Call> call, int index) {
    Endpoint& ep = *endpoints_[static_cast<std::size_t>(index)];
    ++call->attempts;
    call->endpoint = index;
    call->streamed = false;
    ++ep.state.busy;
    emit endpointChanged(index);
    std::function<void(const std::string&)> tokens;
    if (call->on_token)
        tokens = [call](const std::string& chunk) {
            call->streamed = true;
            call->on_token(chunk);
        };
    call->client_id = ep.client->chat(
        call->request, [this, call, index](const ChatResult& r) { finished(call, index, r); }, std::move(tokens));
}

void EndpointPool::finished(std::shared_ptr<Call> call, int index, const ChatResult& result) {
    Endpoint& ep = *endpoints_[static_cast<std::size_t>(index)];
    --ep.state.busy;
    call->endpoint = -1;
    const bool fail_over = endpoints_.size() > 1 && !call->cancelled && endpointFault(result.status) &&
                           call->attempts < config_.max_attempts;
    if (fail_over) {
        ++ep.state.failed;
        markDown(index, result.status.error);
        qCInfo(lcPool) << "request" << call->id << "moves on from" << ep.state.endpoint << ":"
                       << result.status.error.c_str();
        if (call->streamed && call->on_restart) call->on_restart();
        queue_.push_front(std::move(call));
        pump();
        return;
    }
    if (result.status.ok()) ++ep.state.served;
    emit endpointChanged(index);
    calls_.erase(call->id);
    pump();
    call->done(result, index);
}

void EndpointPool::markDown(int index, const std::string& why) {
    Endpoint& ep = *endpoints_[static_cast<std::size_t>(index)];
    ep.state.last_error = why;
    emit endpointChanged(index);
    if (ep.state.health == EndpointHealth::Down) return;
    ep.state.health = EndpointHealth::Down;
    ep.probe_delay_ms = config_.probe_initial_ms;
    qCWarning(lcPool) << "model server" << ep.state.endpoint << "is down:" << why.c_str();
    ep.probe_timer->start(ep.probe_delay_ms);
}

void EndpointPool::probe(int index) {
    Endpoint& ep = *endpoints_[static_cast<std::size_t>(index)];
    if (ep.probing) return;
    ep.probing = true;
    ep.client->tags([this, index](const ollama::TagsResult& r) {
        Endpoint& e = *endpoints_[static_cast<std::size_t>(index)];
        e.probing = false;
        if (r.status.ok()) {
            e.state.health = EndpointHealth::Healthy;
            e.state.last_error.clear();
            e.probe_delay_ms = config_.probe_initial_ms;
            qCInfo(lcPool) << "model server" << e.state.endpoint << "answers again";
            emit endpointChanged(index);
            pump();
            return;
        }
        e.state.last_error = r.status.error;
        e.probe_delay_ms = std::min(config_.probe_max_ms, e.probe_delay_ms * 2);
        e.probe_timer->start(e.probe_delay_ms);
        emit endpointChanged(index);
    });
}

void EndpointPool::giveUp() {
    std::deque<std::shared_ptr<Call>> waiting;
    waiting.swap(queue_);
    std::string last;
    for (const auto& ep : endpoints_)
        if (!ep->state.last_error.empty()) last = ep->state.last_error;
    for (auto& call : waiting) {
        ChatResult r;
        r.status.kind = ErrorKind::Connection;
        r.status.attempts = call->attempts;
        r.status.error = "No model server in the pool answered for " +
                         std::to_string(std::max(1, config_.all_down_give_up_ms / 60'000)) + " min" +
                         (last.empty() ? std::string(".") : " (last: " + last + ").");
        calls_.erase(call->id);
        call->done(r, -1);
    }
}

void EndpointPool::cancel(PoolRequestId id) {
    const auto it = calls_.find(id);
    if (it == calls_.end()) return;
    std::shared_ptr<Call> call = it->second;
    call->cancelled = true;
    if (call->endpoint >= 0) {
        endpoints_[static_cast<std::size_t>(call->endpoint)]->client->cancel(call->client_id);
        return;
    }
    queue_.erase(std::remove(queue_.begin(), queue_.end(), call), queue_.end());
    calls_.erase(it);
    QTimer::singleShot(0, this, [call] {
        ChatResult r;
        r.status.kind = ErrorKind::Cancelled;
        r.status.error = "cancelled";
        call->done(r, -1);
    });
}

ChatId EndpointPool::chat(core::ModelStage, const ollama::ChatRequest& request, Done done,
                          std::function<void(const std::string&)> on_token, std::function<void()> on_restart) {
    const std::string model = request.model;
    return chat(
        request,
        [this, model, done = std::move(done)](const ChatResult& r, int served_by) { done(r, servedBy(served_by, model)); },
        std::move(on_token), std::move(on_restart));
}

ServedBy EndpointPool::servedBy(int index, const std::string& model) const {
    if (index < 0 || index >= endpointCount()) return {};
    const Endpoint& ep = *endpoints_[static_cast<std::size_t>(index)];
    return {ep.state.endpoint.toStdString(), ep.client->digestOf(model)};
}

std::vector<QUrl> EndpointPool::endpoints() const {
    std::vector<QUrl> out;
    for (const auto& ep : endpoints_) out.push_back(ep->client->config().endpoint);
    return out;
}

void EndpointPool::checkModels(const std::vector<StageNeed>& needs, std::function<void(const ollama::ModelCheck&)> done) {
    std::vector<ollama::ModelNeed> plain;
    for (const auto& n : needs) plain.push_back(n.need);
    checkModels(mergeNeeds(plain), std::move(done));
}

void EndpointPool::checkModels(const std::vector<ollama::ModelNeed>& needs,
                               std::function<void(const ollama::ModelCheck&)> done) {
    if (endpoints_.empty()) {
        ollama::ModelCheck none;
        none.status.kind = ErrorKind::Connection;
        none.status.error = none.message = "No model server is configured for this stage; add one to the servers file.";
        QTimer::singleShot(0, this, [done, none] { done(none); });
        return;
    }
    struct Gather {
        std::vector<ollama::ModelCheck> checks;
        std::size_t left = 0;
    };
    auto gather = std::make_shared<Gather>();
    gather->checks.resize(endpoints_.size());
    gather->left = endpoints_.size();
    for (std::size_t i = 0; i < endpoints_.size(); ++i) {
        endpoints_[i]->client->checkModels(needs, [this, gather, i, done](const ollama::ModelCheck& c) {
            gather->checks[i] = c;
            if (--gather->left > 0) return;
            if (gather->checks.size() == 1) {
                done(gather->checks.front());
                return;
            }
            // Every server must have the models: a request may go to any of them.
            ollama::ModelCheck all = gather->checks.front();
            all.message.clear();
            all.missing.clear();
            all.incapable.clear();
            for (std::size_t k = 0; k < gather->checks.size(); ++k) {
                const ollama::ModelCheck& one = gather->checks[k];
                if (all.status.ok() && !one.status.ok()) all.status = one.status;
                for (const auto& m : one.missing)
                    if (std::find(all.missing.begin(), all.missing.end(), m) == all.missing.end()) all.missing.push_back(m);
                for (const auto& m : one.incapable)
                    if (std::find(all.incapable.begin(), all.incapable.end(), m) == all.incapable.end())
                        all.incapable.push_back(m);
                const std::string where = endpoints_[k]->state.endpoint.toStdString();
                std::string text = one.message;
                if (text.empty() && !one.status.ok()) text = one.status.error;
                std::size_t from = 0;
                while (from < text.size()) {
                    std::size_t to = text.find('\n', from);
                    if (to == std::string::npos) to = text.size();
                    if (to > from) all.message += "On " + where + ": " + text.substr(from, to - from) + "\n";
                    from = to + 1;
                }
            }
            done(all);
        });
    }
}

void EndpointPool::contextLength(core::ModelStage, const std::string& model, std::function<void(int)> done) {
    if (endpoints_.empty()) {
        QTimer::singleShot(0, this, [done] { done(0); });
        return;
    }
    auto smallest = std::make_shared<int>(0);
    auto left = std::make_shared<std::size_t>(endpoints_.size());
    for (const auto& ep : endpoints_) {
        ep->client->show(model, [smallest, left, done](const ollama::ShowResult& r) {
            if (r.status.ok() && r.context_length > 0)
                *smallest = *smallest == 0 ? r.context_length : std::min(*smallest, r.context_length);
            if (--*left == 0) done(*smallest);
        });
    }
}

std::vector<ollama::ModelNeed> mergeNeeds(const std::vector<ollama::ModelNeed>& needs) {
    std::vector<ollama::ModelNeed> out;
    for (const auto& n : needs) {
        const auto same = std::find_if(out.begin(), out.end(),
                                       [&](const ollama::ModelNeed& o) { return ollama::modelNameMatches(o.model, n.model); });
        if (same == out.end()) {
            out.push_back(n);
            continue;
        }
        for (const auto& c : n.capabilities)
            if (std::find(same->capabilities.begin(), same->capabilities.end(), c) == same->capabilities.end())
                same->capabilities.push_back(c);
        same->use += " and " + n.use;
    }
    return out;
}

void EndpointPool::cancelAll() {
    std::vector<PoolRequestId> ids;
    for (const auto& [id, call] : calls_) ids.push_back(id);
    for (const PoolRequestId id : ids) cancel(id);
}

}  // namespace sitewalk::ai::serving
