#pragma once
// The model servers of an analysis, stage by stage: one EndpointPool per distinct list of
// servers in the servers file, so stages that name the same servers share one pool and its
// slots (a server named in two different lists is counted in both). Without a servers file,
// one pool of the one configured endpoint serves every stage: the single-server behaviour.
//
// Threads: create it on the AI worker thread and call it only there; it owns its pools.
#include <QObject>
#include <filesystem>
#include <map>
#include <memory>
#include <vector>

#include "ai/serving/chat_service.hpp"
#include "ai/serving/endpoint_pool.hpp"
#include "ai/serving/server_list.hpp"

namespace sitewalk::ai::serving {

// The chat stages: the embedding stage has its own client (retrieval builds its index first).
inline constexpr core::ModelStage kChatStages[] = {core::ModelStage::Caption, core::ModelStage::Rules,
                                                   core::ModelStage::Assessment, core::ModelStage::Report};

class StagePools : public QObject, public ChatService {
    Q_OBJECT
public:
    // Each stage's servers of `list`, with `base`'s patience settings and each server's key
    // from `keys_dir`; `patience` gives the probe and fail-over settings.
    StagePools(const ServerList& list, const ollama::OllamaConfig& base, const std::filesystem::path& keys_dir,
               const PoolConfig& patience = {}, QObject* parent = nullptr);
    // One server for every stage.
    explicit StagePools(const ollama::OllamaConfig& single, QObject* parent = nullptr);
    ~StagePools() override;

    ChatId chat(core::ModelStage stage, const ollama::ChatRequest& request, Done done,
                std::function<void(const std::string& chunk)> on_token = {},
                std::function<void()> on_restart = {}) override;
    void cancel(ChatId id) override;
    void checkModels(const std::vector<StageNeed>& needs, std::function<void(const ollama::ModelCheck&)> done) override;
    void contextLength(core::ModelStage stage, const std::string& model, std::function<void(int)> done) override;
    std::vector<QUrl> endpoints() const override;

    // The distinct pools, for the console's status bar (each has endpointChanged/state(i)).
    const std::vector<EndpointPool*>& pools() const { return views_; }
    EndpointPool& poolOf(core::ModelStage stage) const;
    // The slots of every server, each counted once per pool it is in.
    int capacity() const;

private:
    void add(core::ModelStage stage, const std::vector<std::string>& names, PoolConfig config);

    std::vector<std::unique_ptr<EndpointPool>> pools_;
    std::vector<EndpointPool*> views_;
    std::map<std::vector<std::string>, EndpointPool*> by_servers_;
    std::map<core::ModelStage, EndpointPool*> by_stage_;
    std::map<ChatId, std::pair<EndpointPool*, ChatId>> calls_;   // ours -> the pool's
    ChatId next_id_ = 1;
};

}  // namespace sitewalk::ai::serving
