#include "ai/serving/server_list.hpp"

#include <algorithm>
#include <fstream>
#include <set>

#include "core/types/secret_file.hpp"

namespace sitewalk::ai::serving {

using nlohmann::json;
namespace fs = std::filesystem;

static constexpr std::pair<core::ModelStage, const char*> kStageKeys[]{
    {core::ModelStage::Caption, "caption"}, {core::ModelStage::Rules, "rules"},
    {core::ModelStage::Assessment, "assess"}, {core::ModelStage::Report, "report"},
    {core::ModelStage::Embed, "embed"}};

const char* stageKey(core::ModelStage stage) {
    for (const auto& [s, key] : kStageKeys)
        if (s == stage) return key;
    return "caption";
}

bool validServerName(const std::string& name) {
    if (name.empty() || name.size() > 64 || name == "." || name == "..") return false;
    for (const char c : name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-')) return false;
    return true;
}

fs::path apiKeyFile(const fs::path& keys_dir, const std::string& name) { return keys_dir / (name + ".key"); }

const ModelServer* ServerList::find(const std::string& name) const {
    const auto it = std::find_if(servers.begin(), servers.end(), [&](const ModelServer& s) { return s.name == name; });
    return it == servers.end() ? nullptr : &*it;
}

bool ServerList::serves(core::ModelStage stage, const std::string& name) const {
    const auto named = stages.find(stage);
    if (named == stages.end()) return find(name) != nullptr;
    return std::find(named->second.begin(), named->second.end(), name) != named->second.end();
}

std::vector<ModelServer> ServerList::forStage(core::ModelStage stage) const {
    const auto named = stages.find(stage);
    if (named == stages.end()) return servers;
    std::vector<ModelServer> out;
    for (const auto& name : named->second)
        if (const ModelServer* s = find(name)) out.push_back(*s);
    return out;
}

json ServerList::toJson() const {
    json list = json::array();
    for (const auto& s : servers)
        list.push_back({{"name", s.name}, {"url", s.url.toString(QUrl::RemovePassword).toStdString()},
                        {"protocol", ollama::toString(s.protocol)}, {"capacity", s.capacity}});
    json j{{"servers", std::move(list)}};
    if (!stages.empty()) {
        json st = json::object();
        for (const auto& [stage, names] : stages) st[stageKey(stage)] = names;
        j["stages"] = std::move(st);
    }
    return j;
}

ServerList ServerList::single(const QUrl& endpoint, int capacity) {
    ServerList l;
    l.servers.push_back({"ollama", endpoint, ollama::Protocol::Ollama, std::max(1, capacity)});
    return l;
}

static QString q(const std::string& s) { return QString::fromStdString(s); }

std::variant<ServerList, QString> ServerList::fromJson(const json& j) {
    if (!j.is_object() || !j.contains("servers") || !j["servers"].is_array() || j["servers"].empty())
        return ServerText::tr("The servers file needs a \"servers\" list with at least one server.");
    ServerList out;
    std::set<std::string> names;
    for (std::size_t i = 0; i < j["servers"].size(); ++i) {
        const json& e = j["servers"][i];
        const QString where = ServerText::tr("Server %1 in the servers file").arg(i + 1);
        if (!e.is_object()) return ServerText::tr("%1 is not an object with a name and a url.").arg(where);
        for (const char* secret : {"api_key", "key", "token", "password"})
            if (e.contains(secret))
                return ServerText::tr(
                           "%1 has \"%2\": API keys do not go into the servers file. Remove it and keep the "
                           "key with: sitewalk-cli servers key NAME --from-file FILE")
                    .arg(where, QString::fromLatin1(secret));
        ModelServer s;
        s.name = e.value("name", json()).is_string() ? e["name"].get<std::string>() : std::string{};
        if (!validServerName(s.name))
            return ServerText::tr(
                       "%1 needs a \"name\" of 1 to 64 letters, digits, dots, dashes or underscores "
                       "(it names the server in messages and its key file).")
                .arg(where);
        if (!names.insert(s.name).second)
            return ServerText::tr("Two servers are named \"%1\"; give each its own name.").arg(q(s.name));
        const std::string url = e.value("url", json()).is_string() ? e["url"].get<std::string>() : std::string{};
        s.url = QUrl(q(url));
        if (!s.url.isValid() || s.url.host().isEmpty() ||
            (s.url.scheme() != QLatin1String("http") && s.url.scheme() != QLatin1String("https")))
            return ServerText::tr("The server \"%1\" needs a \"url\" such as http://127.0.0.1:11434 or "
                                  "https://gpu.example:8000.")
                .arg(q(s.name));
        if (!s.url.password().isEmpty())
            return ServerText::tr("The url of \"%1\" holds a password; leave it out and keep the key with: "
                                  "sitewalk-cli servers key %1 --from-file FILE")
                .arg(q(s.name));
        const std::string protocol = e.value("protocol", std::string("ollama"));
        const auto p = ollama::protocolFromString(protocol);
        if (!p)
            return ServerText::tr("The server \"%1\" has protocol \"%2\"; use \"ollama\" (Ollama) or \"openai\" "
                                  "(vLLM, llama.cpp, LM Studio, TGI).")
                .arg(q(s.name), q(protocol));
        s.protocol = *p;
        const json cap = e.value("capacity", json(1));
        if (!cap.is_number_integer() || cap.get<int>() < 1 || cap.get<int>() > kMaxServerCapacity)
            return ServerText::tr("The capacity of \"%1\" must be a whole number from 1 to %2 (the requests it "
                                  "serves at once).")
                .arg(q(s.name))
                .arg(kMaxServerCapacity);
        s.capacity = cap.get<int>();
        out.servers.push_back(std::move(s));
    }
    if (const auto st = j.find("stages"); st != j.end()) {
        if (!st->is_object())
            return ServerText::tr("\"stages\" in the servers file must map a stage to a list of server names.");
        for (auto it = st->begin(); it != st->end(); ++it) {
            const auto known = std::find_if(std::begin(kStageKeys), std::end(kStageKeys),
                                            [&](const auto& k) { return it.key() == k.second; });
            if (known == std::end(kStageKeys))
                return ServerText::tr("\"stages\" names \"%1\"; the stages are caption, rules, assess, report "
                                      "and embed.")
                    .arg(q(it.key()));
            if (!it->is_array() || it->empty())
                return ServerText::tr("The stage \"%1\" needs a list of one or more server names.").arg(q(it.key()));
            std::vector<std::string> list;
            for (const auto& n : *it) {
                if (!n.is_string() || !names.count(n.get<std::string>()))
                    return ServerText::tr("The stage \"%1\" names \"%2\", which is not a server in the file.")
                        .arg(q(it.key()), q(n.is_string() ? n.get<std::string>() : n.dump()));
                list.push_back(n.get<std::string>());
            }
            out.stages[known->first] = std::move(list);
        }
    }
    return out;
}

std::variant<ServerList, QString> ServerList::fromFile(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
        return ServerText::tr("Cannot read the servers file %1; check the path.").arg(q(file.string()));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.size() > (1 << 20))
        return ServerText::tr("The servers file %1 is larger than 1 MB; it should list a few servers.")
            .arg(q(file.string()));
    const json j = json::parse(text, nullptr, false);
    if (j.is_discarded())
        return ServerText::tr("The servers file %1 is not valid JSON.").arg(q(file.string()));
    return fromJson(j);
}

PoolConfig poolFor(const ServerList& list, core::ModelStage stage, const ollama::OllamaConfig& base,
                   const fs::path& keys_dir) {
    PoolConfig pool;
    for (const auto& s : list.forStage(stage)) {
        PoolEndpoint e;
        e.config = base;
        e.config.endpoint = s.url;
        e.config.protocol = s.protocol;
        e.config.max_in_flight = s.capacity;
        e.config.api_key.clear();
        if (!keys_dir.empty())
            if (const auto key = core::readSecretFile(apiKeyFile(keys_dir, s.name)))
                e.config.api_key = QByteArray::fromStdString(*key);
        pool.endpoints.push_back(std::move(e));
    }
    return pool;
}

}  // namespace sitewalk::ai::serving
