#include "ai/ollama/ollama_json.hpp"

#include <QByteArray>
#include <algorithm>
#include <cctype>

namespace sitewalk::ai::ollama {

using nlohmann::json;

const char* toString(ErrorKind kind) {
    switch (kind) {
        case ErrorKind::None: return "none";
        case ErrorKind::Connection: return "connection";
        case ErrorKind::Interrupted: return "interrupted";
        case ErrorKind::Timeout: return "timeout";
        case ErrorKind::Stalled: return "stalled";
        case ErrorKind::Http: return "http";
        case ErrorKind::ModelMissing: return "model_missing";
        case ErrorKind::ModelError: return "model_error";
        case ErrorKind::Malformed: return "malformed";
        case ErrorKind::Cancelled: return "cancelled";
    }
    return "unknown";
}

json ChatOptions::toJson() const {
    json o = json::object();
    if (temperature) o["temperature"] = *temperature;
    if (seed) o["seed"] = *seed;
    if (num_ctx) o["num_ctx"] = *num_ctx;
    if (num_predict) o["num_predict"] = *num_predict;
    if (!stop.empty()) o["stop"] = stop;
    return o;
}

static json keepAliveValue(const std::string& keep_alive) {
    // Ollama takes a duration string ("10m") or a number of seconds (-1 = forever).
    bool numeric = !keep_alive.empty();
    for (std::size_t i = 0; i < keep_alive.size(); ++i)
        numeric = numeric && (std::isdigit(static_cast<unsigned char>(keep_alive[i])) ||
                              (i == 0 && keep_alive[i] == '-'));
    if (numeric) return std::stoi(keep_alive);
    return keep_alive;
}

std::string chatBody(const ChatRequest& request, const std::string& default_keep_alive) {
    // Ordered, so the schema in "format" keeps its key order on the wire.
    using ordered = nlohmann::ordered_json;
    ordered messages = ordered::array();
    for (const auto& m : request.messages) {
        ordered jm{{"role", m.role}, {"content", m.content}};
        if (!m.images.empty()) {
            ordered images = ordered::array();
            for (const auto& img : m.images) {
                const QByteArray raw(reinterpret_cast<const char*>(img.data()),
                                     static_cast<qsizetype>(img.size()));
                images.push_back(raw.toBase64().toStdString());
            }
            jm["images"] = std::move(images);
        }
        messages.push_back(std::move(jm));
    }
    ordered body{{"model", request.model}, {"messages", std::move(messages)}, {"stream", request.stream}};
    if (!request.format.is_null()) body["format"] = request.format;
    const json options = request.options.toJson();
    if (!options.empty()) body["options"] = ordered(options);
    const std::string& keep = request.keep_alive.empty() ? default_keep_alive : request.keep_alive;
    if (!keep.empty()) body["keep_alive"] = keepAliveValue(keep);
    return body.dump();
}

static std::int64_t int64At(const json& j, const char* key) {
    const auto it = j.find(key);
    return it != j.end() && it->is_number() ? it->get<std::int64_t>() : 0;
}

bool foldChatChunk(const json& chunk, ChatResult& result) {
    if (!chunk.is_object()) {
        result.status.kind = ErrorKind::Malformed;
        result.status.error = "Ollama sent a reply line that is not a JSON object.";
        return false;
    }
    if (const auto err = chunk.find("error"); err != chunk.end()) {
        const std::string text = err->is_string() ? err->get<std::string>() : err->dump();
        const bool missing = isModelNotFound(text);
        result.status.kind = missing ? ErrorKind::ModelMissing : ErrorKind::ModelError;
        result.status.error = "Ollama reported: " + text;
        return false;
    }
    if (const auto m = chunk.find("model"); m != chunk.end() && m->is_string()) result.model = *m;
    if (const auto msg = chunk.find("message"); msg != chunk.end() && msg->is_object()) {
        if (const auto c = msg->find("content"); c != msg->end() && c->is_string())
            result.content += c->get<std::string>();
        if (const auto t = msg->find("thinking"); t != msg->end() && t->is_string())
            result.thinking += t->get<std::string>();
    }
    if (chunk.value("done", false)) {
        result.done_reason = chunk.value("done_reason", std::string{});
        result.total_duration_ns = int64At(chunk, "total_duration");
        result.load_duration_ns = int64At(chunk, "load_duration");
        result.eval_duration_ns = int64At(chunk, "eval_duration");
        result.prompt_eval_count = static_cast<int>(int64At(chunk, "prompt_eval_count"));
        result.eval_count = static_cast<int>(int64At(chunk, "eval_count"));
    }
    return true;
}

std::string canonicalModelName(std::string_view name) {
    std::string n;
    for (char c : name) n += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const auto slash = n.rfind('/');
    if (n.find(':', slash == std::string::npos ? 0 : slash) == std::string::npos) n += ":latest";
    return n;
}

bool modelNameMatches(std::string_view configured, std::string_view installed) {
    return !configured.empty() && canonicalModelName(configured) == canonicalModelName(installed);
}

bool isModelNotFound(std::string_view error) {
    // Ollama words it "model \"x\" not found, try pulling it first" (loading a model) or
    // "model 'x' not found" (show, embed, newer chat).
    if (error.substr(0, 7) != "model \"" && error.substr(0, 7) != "model '") return false;
    const char quote = error[6];
    const auto close = error.find(quote, 7);
    return close != std::string_view::npos && error.substr(close + 1, 10) == " not found";
}

TagsResult parseTags(const json& body) {
    TagsResult r;
    const auto models = body.find("models");
    if (!body.is_object() || models == body.end() || !models->is_array()) {
        r.status.kind = ErrorKind::Malformed;
        r.status.error = "Ollama's model list (/api/tags) was not in the expected form.";
        return r;
    }
    for (const auto& m : *models) {
        if (!m.is_object()) continue;
        InstalledModel im;
        im.name = m.value("name", m.value("model", std::string{}));
        im.digest = m.value("digest", std::string{});
        im.size = int64At(m, "size");
        if (!im.name.empty()) r.models.push_back(std::move(im));
    }
    return r;
}

ShowResult parseShow(const json& body) {
    ShowResult r;
    if (!body.is_object()) {
        r.status.kind = ErrorKind::Malformed;
        r.status.error = "Ollama's model details (/api/show) were not a JSON object.";
        return r;
    }
    r.raw = body;
    if (const auto info = body.find("model_info"); info != body.end() && info->is_object()) {
        for (auto it = info->begin(); it != info->end(); ++it) {
            const std::string& key = it.key();
            const std::string suffix = ".context_length";
            if (key.size() > suffix.size() && key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0 &&
                it->is_number())
                r.context_length = it->get<int>();
        }
        r.family = info->value("general.architecture", std::string{});
    }
    if (const auto caps = body.find("capabilities"); caps != body.end() && caps->is_array()) {
        r.capabilities_known = true;
        for (const auto& c : *caps)
            if (c.is_string()) r.capabilities.push_back(c.get<std::string>());
    }
    return r;
}

bool ShowResult::has(const std::string& capability) const {
    return !capabilities_known || std::find(capabilities.begin(), capabilities.end(), capability) != capabilities.end();
}

void checkCapabilities(const ModelNeed& need, const ShowResult& shown, ModelCheck& check) {
    std::vector<std::string> lacking;
    for (const auto& c : need.capabilities)
        if (!shown.has(c)) lacking.push_back(c);
    if (lacking.empty()) return;
    check.incapable.push_back(need.model);
    const auto lacks = [&](const char* c) { return std::find(lacking.begin(), lacking.end(), c) != lacking.end(); };
    std::string what;
    if (lacks("embedding"))
        what = "does not make embeddings, but it is set as the model for " + need.use +
               ". Choose an embedding model (for example nomic-embed-text).";
    else if (lacks("completion"))
        what = std::string(shown.has("embedding") ? "only makes embeddings and cannot write text" : "cannot write text") +
               ", but it is set for " + need.use + ". Choose a chat model there.";
    else if (lacks("vision"))
        what = "cannot see images, but it is set for " + need.use +
               ", which sends it camera frames. Choose a vision model there (for example gemma3:12b).";
    else
        what = "lacks " + lacking.front() + ", which " + need.use + " needs.";
    check.message += "The model " + need.model + " " + what + "\n";
}

EmbedResult parseEmbed(const json& body) {
    EmbedResult r;
    const auto e = body.is_object() ? body.find("embeddings") : body.end();
    if (!body.is_object() || e == body.end() || !e->is_array()) {
        r.status.kind = ErrorKind::Malformed;
        r.status.error = "Ollama's embedding reply (/api/embed) had no 'embeddings' array.";
        return r;
    }
    for (const auto& row : *e) {
        std::vector<float> v;
        if (row.is_array())
            for (const auto& x : row)
                if (x.is_number()) v.push_back(x.get<float>());
        r.embeddings.push_back(std::move(v));
    }
    return r;
}

ModelCheck checkInstalled(const std::vector<std::string>& wanted, const TagsResult& tags) {
    ModelCheck c;
    c.status = tags.status;
    if (!tags.status.ok()) {
        c.message = tags.status.error;
        return c;
    }
    for (const auto& w : wanted) {
        bool seen = false;
        for (const auto& m : tags.models) {
            if (modelNameMatches(w, m.name)) {
                c.found.push_back(m);
                seen = true;
                break;
            }
        }
        if (!seen) {
            c.missing.push_back(w);
            c.message += "The model " + w + " is not installed in Ollama; run: ollama pull " + w + "\n";
        }
    }
    return c;
}

}  // namespace sitewalk::ai::ollama
