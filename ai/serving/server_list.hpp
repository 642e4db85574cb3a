#pragma once
// The model servers an analysis may use, as the user lists them in a servers file
// (`--servers FILE` for the CLI; Settings ▸ Model servers in the console):
//
//   {"servers": [{"name": "workstation", "url": "http://10.0.0.5:11434", "protocol": "ollama",
//                 "capacity": 4},
//                {"name": "gpu", "url": "https://gpu.example:8000", "protocol": "openai",
//                 "capacity": 16}],
//    "stages": {"caption": ["gpu"], "assess": ["gpu", "workstation"]}}
//
// A stage not named under "stages" uses every server. API keys never go into the file: each
// server's key is a file of this user's, <keys dir>/<name>.key (mode 0600), set with
// `sitewalk-cli servers key NAME`. A plain value; any thread.
#include <QCoreApplication>
#include <QString>
#include <QUrl>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <variant>
#include <vector>

#include "ai/ollama/ollama_config.hpp"
#include "ai/serving/endpoint_pool.hpp"
#include "core/store/vocabulary.hpp"

namespace sitewalk::ai::serving {

struct ServerText {
    Q_DECLARE_TR_FUNCTIONS(sitewalk::ai::serving::Servers)
};

inline constexpr int kMaxServerCapacity = 64;

struct ModelServer {
    std::string name;          // [A-Za-z0-9._-], 1-64 characters: it names the key file
    QUrl url;
    ollama::Protocol protocol = ollama::Protocol::Ollama;
    int capacity = 1;          // requests it serves at once
};

struct ServerList {
    std::vector<ModelServer> servers;
    std::map<core::ModelStage, std::vector<std::string>> stages;   // absent: every server

    // The server called `name`; null when the list has none.
    const ModelServer* find(const std::string& name) const;
    // Whether `stage` may use the server called `name`.
    bool serves(core::ModelStage stage, const std::string& name) const;
    // The servers of one stage, in the stage's order.
    std::vector<ModelServer> forStage(core::ModelStage stage) const;
    nlohmann::json toJson() const;
    // The list, or what is wrong with it in words that say what to change.
    static std::variant<ServerList, QString> fromJson(const nlohmann::json& j);
    static std::variant<ServerList, QString> fromFile(const std::filesystem::path& file);
    // One Ollama server at `endpoint`: what a run without a servers file uses.
    static ServerList single(const QUrl& endpoint, int capacity);
};

// The stage's key in the servers file: "caption", "rules", "assess", "report", "embed".
const char* stageKey(core::ModelStage stage);

// Whether `name` can name a server (and so its key file).
bool validServerName(const std::string& name);
// Where the key of server `name` is kept: <keys dir>/<name>.key.
std::filesystem::path apiKeyFile(const std::filesystem::path& keys_dir, const std::string& name);

// The pool for one stage: `base` gives the patience settings, each server its URL, protocol,
// capacity and key (read from `keys_dir`; none when the file is absent).
PoolConfig poolFor(const ServerList& list, core::ModelStage stage, const ollama::OllamaConfig& base,
                   const std::filesystem::path& keys_dir);

}  // namespace sitewalk::ai::serving
