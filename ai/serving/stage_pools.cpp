#include "ai/serving/stage_pools.hpp"

#include <QTimer>
#include <algorithm>

namespace sitewalk::ai::serving {

StagePools::StagePools(const ServerList& list, const ollama::OllamaConfig& base, const std::filesystem::path& keys_dir,
                       const PoolConfig& patience, QObject* parent)
    : QObject(parent) {
    for (const core::ModelStage stage : kChatStages) {
        PoolConfig config = poolFor(list, stage, base, keys_dir);
        config.probe_initial_ms = patience.probe_initial_ms;
        config.probe_max_ms = patience.probe_max_ms;
        config.max_attempts = patience.max_attempts;
        config.all_down_give_up_ms = patience.all_down_give_up_ms;
        std::vector<std::string> names;
        for (const auto& s : list.forStage(stage)) names.push_back(s.name);
        add(stage, names, std::move(config));
    }
}

StagePools::StagePools(const ollama::OllamaConfig& single, QObject* parent) : QObject(parent) {
    PoolConfig config;
    config.endpoints.push_back({single});
    for (const core::ModelStage stage : kChatStages) add(stage, {"*"}, config);
}

StagePools::~StagePools() = default;

void StagePools::add(core::ModelStage stage, const std::vector<std::string>& names, PoolConfig config) {
    if (const auto it = by_servers_.find(names); it != by_servers_.end()) {
        by_stage_[stage] = it->second;
        return;
    }
    pools_.push_back(std::make_unique<EndpointPool>(std::move(config), this));
    EndpointPool* pool = pools_.back().get();
    views_.push_back(pool);
    by_servers_[names] = pool;
    by_stage_[stage] = pool;
}

EndpointPool& StagePools::poolOf(core::ModelStage stage) const { return *by_stage_.at(stage); }

int StagePools::capacity() const {
    int n = 0;
    for (const EndpointPool* p : views_)
        for (int i = 0; i < p->endpointCount(); ++i) n += p->state(i).capacity;
    return n;
}

ChatId StagePools::chat(core::ModelStage stage, const ollama::ChatRequest& request, Done done,
                        std::function<void(const std::string&)> on_token, std::function<void()> on_restart) {
    EndpointPool& pool = poolOf(stage);
    const ChatId id = next_id_++;
    // Registered before the pool may answer (it never answers within chat(), but be sure).
    calls_[id] = {&pool, 0};
    const ChatId inner = pool.chat(
        stage, request,
        [this, id, done = std::move(done)](const ollama::ChatResult& r, const ServedBy& by) {
            calls_.erase(id);
            done(r, by);
        },
        std::move(on_token), std::move(on_restart));
    if (const auto it = calls_.find(id); it != calls_.end()) it->second.second = inner;
    return id;
}

void StagePools::cancel(ChatId id) {
    const auto it = calls_.find(id);
    if (it == calls_.end()) return;
    it->second.first->cancel(it->second.second);
}

void StagePools::checkModels(const std::vector<StageNeed>& needs, std::function<void(const ollama::ModelCheck&)> done) {
    // One check per pool, over the needs of the stages it serves.
    std::vector<std::pair<EndpointPool*, std::vector<ollama::ModelNeed>>> per_pool;
    for (const auto& n : needs) {
        EndpointPool* pool = &poolOf(n.stage);
        auto it = std::find_if(per_pool.begin(), per_pool.end(), [&](const auto& e) { return e.first == pool; });
        if (it == per_pool.end()) {
            per_pool.push_back({pool, {}});
            it = std::prev(per_pool.end());
        }
        it->second.push_back(n.need);
    }
    if (per_pool.empty()) {
        QTimer::singleShot(0, this, [done] { done(ollama::ModelCheck{}); });
        return;
    }
    struct Gather {
        ollama::ModelCheck all;
        std::size_t left = 0;
        bool first = true;
    };
    auto gather = std::make_shared<Gather>();
    gather->left = per_pool.size();
    for (auto& [pool, pool_needs] : per_pool) {
        pool->checkModels(mergeNeeds(pool_needs), [gather, done](const ollama::ModelCheck& c) {
            ollama::ModelCheck& all = gather->all;
            if (gather->first) {
                all = c;
                gather->first = false;
            } else {
                if (all.status.ok() && !c.status.ok()) all.status = c.status;
                for (const auto& m : c.missing)
                    if (std::find(all.missing.begin(), all.missing.end(), m) == all.missing.end()) all.missing.push_back(m);
                for (const auto& m : c.incapable)
                    if (std::find(all.incapable.begin(), all.incapable.end(), m) == all.incapable.end())
                        all.incapable.push_back(m);
                // The same line from two pools (a server in both) is said once.
                std::size_t from = 0;
                while (from < c.message.size()) {
                    std::size_t to = c.message.find('\n', from);
                    if (to == std::string::npos) to = c.message.size();
                    const std::string line = c.message.substr(from, to - from) + "\n";
                    if (to > from && all.message.find(line) == std::string::npos) all.message += line;
                    from = to + 1;
                }
                all.found.insert(all.found.end(), c.found.begin(), c.found.end());
            }
            if (--gather->left == 0) done(all);
        });
    }
}

void StagePools::contextLength(core::ModelStage stage, const std::string& model, std::function<void(int)> done) {
    poolOf(stage).contextLength(stage, model, std::move(done));
}

std::vector<QUrl> StagePools::endpoints() const {
    std::vector<QUrl> out;
    for (const EndpointPool* p : views_)
        for (const QUrl& u : p->endpoints())
            if (std::find(out.begin(), out.end(), u) == out.end()) out.push_back(u);
    return out;
}

}  // namespace sitewalk::ai::serving
