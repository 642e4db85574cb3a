#include "tests/ai/fake_ollama/fake_ollama_server.hpp"

#include <QPointer>
#include <QTcpSocket>
#include <QTimeZone>
#include <QTimer>
#include <QDateTime>
#include <algorithm>
#include <cctype>
#include <memory>
#include <sstream>

#include "tests/ai/fake_ollama/fake_openai.hpp"
#include "tests/ai/fake_ollama/fake_protocol.hpp"
#include "tests/ai/fake_ollama/fake_replies.hpp"

namespace sitewalk::test {

using nlohmann::json;

// The version this fake follows (the API of Ollama 0.11, /api/show "capabilities" included).
static const char* const kVersion = "0.11.4";
// Requests larger than this are refused (Ollama has no such bound; ours keeps a test's memory sane).
static const qsizetype kMaxRequestBytes = 256 << 20;

static std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// A name as Ollama resolves it: case-insensitive, ":latest" when no tag is given.
static std::string canonical(const std::string& name) {
    std::string n = lower(name);
    const auto slash = n.rfind('/');
    if (n.find(':', slash == std::string::npos ? 0 : slash) == std::string::npos) n += ":latest";
    return n;
}

static std::string rfc3339(std::chrono::system_clock::time_point t) {
    return QDateTime::fromMSecsSinceEpoch(std::chrono::duration_cast<std::chrono::milliseconds>(t.time_since_epoch()).count(), QTimeZone::utc())
        .toString(Qt::ISODateWithMs).toStdString();
}

static std::string nowText() { return rfc3339(std::chrono::system_clock::now()); }

// A 64-hex digest as /api/tags shows it, from the script's (possibly short) one.
static std::string fullDigest(const std::string& d) {
    std::string hex = d.rfind("sha256:", 0) == 0 ? d.substr(7) : d;
    while (hex.size() < 64) hex += hex.empty() ? std::string("0") : hex;
    return hex.substr(0, 64);
}

static std::string familyOf(const FakeModel& m) { return m.family.empty() ? modelFamily(m.name) : m.family; }
static std::vector<std::string> capabilitiesOf(const FakeModel& m) {
    return m.capabilities.empty() ? modelCapabilities(m.name) : m.capabilities;
}
static bool can(const FakeModel& m, const std::string& capability) {
    const auto caps = capabilitiesOf(m);
    return std::find(caps.begin(), caps.end(), capability) != caps.end();
}

static ojson detailsOf(const FakeModel& m) {
    return ojson{{"parent_model", ""}, {"format", "gguf"}, {"family", familyOf(m)}, {"families", {familyOf(m)}},
                 {"parameter_size", m.parameter_size}, {"quantization_level", m.quantization_level}};
}

static QByteArray statusText(int status) {
    switch (status) {
        case 200: return "OK";
        case 400: return "Bad Request";
        case 404: return "Not Found";
        case 405: return "Method Not Allowed";
        case 413: return "Request Entity Too Large";
        case 500: return "Internal Server Error";
        case 503: return "Service Unavailable";
        default: return "Status";
    }
}

static QByteArray dateHeader() {
    return "Date: " + QDateTime::currentDateTimeUtc().toString(QStringLiteral("ddd, dd MMM yyyy hh:mm:ss 'GMT'")).toLatin1() + "\r\n";
}

static void sendStreamHead(QTcpSocket* s) {
    s->write("HTTP/1.1 200 OK\r\nContent-Type: application/x-ndjson\r\n" + dateHeader() +
             "Transfer-Encoding: chunked\r\n\r\n");
}

static void sendChunk(QTcpSocket* s, const QByteArray& data) {
    s->write(QByteArray::number(data.size(), 16) + "\r\n" + data + "\r\n");
    s->flush();
}

static void endStream(QTcpSocket* s) {
    s->write("0\r\n\r\n");
    s->flush();
}

static QByteArray line(const json& j) { return QByteArray::fromStdString(j.dump()) + "\n"; }
static QByteArray line(const ojson& j) { return QByteArray::fromStdString(j.dump()) + "\n"; }

// One byte every `interval_ms` of a reply that never ends (a chunked stream line, or a
// body shorter than its Content-Length): every byte re-arms a client's idle time-out.
static void trickle(QTcpSocket* s, bool chunked, int interval_ms) {
    const QByteArray opening = chunked ? QByteArray(R"({"model":"x","message":{"role":"assistant","content":")")
                                       : QByteArray(R"({"models":[{"name":")");
    if (chunked)
        sendStreamHead(s);
    else
        s->write("HTTP/1.1 200 OK\r\nContent-Type: application/json\r\nContent-Length: 1000000000\r\n"
                 "Connection: close\r\n\r\n");
    auto* timer = new QTimer(s);  // dies with the socket
    auto sent = std::make_shared<qsizetype>(0);
    QObject::connect(timer, &QTimer::timeout, s, [s, chunked, opening, sent] {
        const QByteArray byte = *sent < opening.size() ? opening.mid(*sent, 1) : QByteArray("a");
        ++*sent;
        if (chunked) {
            sendChunk(s, byte);
        } else {
            s->write(byte);
            s->flush();
        }
    });
    timer->start(std::max(1, interval_ms));
}

// A well-formed reply of about `bytes` bytes: stream lines of 64 KB of content, or one
// /api/tags object with a long model list.
static void sendHuge(QTcpSocket* s, bool chunked, long long bytes, const std::string& model) {
    const std::string piece(64 * 1024, 'a');
    if (chunked) {
        sendStreamHead(s);
        for (long long sent = 0; sent < bytes;) {
            const QByteArray l = line(json{{"model", model}, {"message", {{"role", "assistant"}, {"content", piece}}}, {"done", false}});
            sendChunk(s, l);
            sent += l.size();
        }
        sendChunk(s, line(json{{"model", model}, {"message", {{"role", "assistant"}, {"content", ""}}}, {"done", true}}));
        endStream(s);
        s->disconnectFromHost();
        return;
    }
    json models = json::array();
    for (long long sent = 0; sent < bytes; sent += static_cast<long long>(piece.size()) + 40)
        models.push_back({{"name", "m" + std::to_string(models.size())}, {"digest", piece}});
    const QByteArray body = line(json{{"models", models}});
    s->write("HTTP/1.1 200 OK\r\nContent-Type: application/json; charset=utf-8\r\nContent-Length: " +
             QByteArray::number(body.size()) + "\r\nConnection: close\r\n\r\n" + body);
    s->disconnectFromHost();
}

FakeOllamaServer::FakeOllamaServer(FakeScript script, QObject* parent)
    : QObject(parent), script_(std::move(script)) {
    connect(&server_, &QTcpServer::newConnection, this, &FakeOllamaServer::onConnection);
}

bool FakeOllamaServer::listen(quint16 port) { return server_.listen(QHostAddress::LocalHost, port); }
quint16 FakeOllamaServer::port() const { return server_.serverPort(); }
QString FakeOllamaServer::url() const { return QStringLiteral("http://127.0.0.1:%1").arg(port()); }

void FakeOllamaServer::setScript(FakeScript script) { script_ = std::move(script); }
void FakeOllamaServer::addRule(FakeRule rule) { script_.rules.push_back(std::move(rule)); }

std::vector<SeenRequest> FakeOllamaServer::requests() const {
    std::lock_guard lock(mutex_);
    return seen_;
}

int FakeOllamaServer::count(const std::string& path) const {
    std::lock_guard lock(mutex_);
    int n = 0;
    for (const auto& r : seen_) n += r.path == path;
    return n;
}

int FakeOllamaServer::chatCount(const std::string& marker) const {
    std::lock_guard lock(mutex_);
    int n = 0;
    for (const auto& r : seen_)
        if (r.path == "/api/chat" && r.body.is_object() && r.body.dump().find(marker) != std::string::npos) ++n;
    return n;
}

void FakeOllamaServer::onConnection() {
    while (QTcpSocket* s = server_.nextPendingConnection()) {
        ++connections_;
        connect(s, &QTcpSocket::readyRead, this, [this, s] { onData(s); });
        connect(s, &QTcpSocket::disconnected, s, &QObject::deleteLater);
    }
}

// Requests are read one at a time: the next one only once the answer to this one is complete
// (HTTP/1.1 keep-alive; clients do not pipeline).
void FakeOllamaServer::onData(QTcpSocket* s) {
    QByteArray buf = s->property("buf").toByteArray() + s->readAll();
    s->setProperty("buf", buf);
    if (s->property("busy").toBool() || s->property("closing").toBool()) return;
    const qsizetype end = buf.indexOf("\r\n\r\n");
    if (end < 0) {
        if (buf.size() > 64 * 1024) {
            s->setProperty("close", true);
            reply(s, 431, "");
        }
        return;
    }
    const QByteArray head = buf.left(end);
    const QList<QByteArray> lines = head.split('\n');
    qsizetype length = 0;
    bool close = false;
    const QList<QByteArray> request_line = lines.value(0).trimmed().split(' ');
    if (request_line.value(2) == "HTTP/1.0") close = true;
    bool bad_length = false;
    for (const QByteArray& l : lines.mid(1)) {
        const qsizetype colon = l.indexOf(':');
        if (colon <= 0) continue;
        const QByteArray name = l.left(colon).trimmed().toLower(), value = l.mid(colon + 1).trimmed();
        if (name == "content-length") length = value.toLongLong(&bad_length), bad_length = !bad_length || length < 0;
        if (name == "authorization") s->setProperty("authorization", value);
        if (name == "connection") close = value.toLower() == "close" ? true : value.toLower() == "keep-alive" ? false : close;
    }
    s->setProperty("close", close);
    if (bad_length || length > kMaxRequestBytes) {
        s->setProperty("close", true);
        s->setProperty("busy", true);
        s->setProperty("buf", QByteArray());
        if (bad_length) error(s, 400, "invalid Content-Length");
        else reply(s, 413, "");
        return;
    }
    if (buf.size() < end + 4 + length) return;
    s->setProperty("buf", buf.mid(end + 4 + length));
    s->setProperty("busy", true);
    handle(s, request_line.value(0).toStdString(), request_line.value(1).toStdString(), buf.mid(end + 4, length));
}

void FakeOllamaServer::responded(QTcpSocket* s) {
    s->flush();
    if (s->property("close").toBool()) {
        s->setProperty("closing", true);
        s->disconnectFromHost();
        return;
    }
    s->setProperty("busy", false);
    QPointer<QTcpSocket> sp(s);
    if (!s->property("buf").toByteArray().isEmpty())
        QTimer::singleShot(0, this, [this, sp] { if (sp) onData(sp); });
}

void FakeOllamaServer::reply(QTcpSocket* s, int status, const QByteArray& body, const QByteArray& type) {
    QByteArray head = "HTTP/1.1 " + QByteArray::number(status) + " " + statusText(status) + "\r\n";
    head += "Content-Type: " + type + "\r\n" + dateHeader() + "Content-Length: " + QByteArray::number(body.size()) + "\r\n";
    if (s->property("close").toBool()) head += "Connection: close\r\n";
    s->write(head + "\r\n" + body);
    responded(s);
}

void FakeOllamaServer::error(QTcpSocket* s, int status, const std::string& text) {
    reply(s, status, QByteArray::fromStdString(json{{"error", text}}.dump()));
}

bool FakeOllamaServer::installed(const std::string& model, FakeModel* out) const {
    if (model.empty()) return false;
    for (const auto& m : script_.models) {
        if (canonical(m.name) == canonical(model)) {
            if (out) *out = m;
            return true;
        }
    }
    return false;
}

int FakeOllamaServer::load(const FakeModel& m, double keep_alive_s) {
    const std::string key = canonical(m.name);
    const auto now = std::chrono::system_clock::now();
    auto it = loaded_.find(key);
    const bool was_loaded = it != loaded_.end() && (it->second.pinned || it->second.expires > now);
    // A load goes on when the request that started it gives up; a later request waits for the rest.
    const auto ready = was_loaded ? it->second.ready : now + std::chrono::milliseconds(m.load_ms);
    const int wait = static_cast<int>(std::max<long long>(0, std::chrono::duration_cast<std::chrono::milliseconds>(ready - now).count()));
    if (keep_alive_s == 0) {
        loaded_.erase(key);
        return wait;
    }
    Loaded& l = loaded_[key];
    l.model = m;
    l.ready = ready;
    l.pinned = keep_alive_s < 0;
    l.expires = ready + std::chrono::milliseconds(static_cast<long long>(std::max(0.0, keep_alive_s) * 1000));
    return wait;
}

const FakeRule* FakeOllamaServer::takeRule(const std::string& path, const std::string& model, const std::string& text) {
    for (auto& r : script_.rules) {
        if (r.times == 0 || r.path != path) continue;
        if (!r.model.empty() && r.model != model) continue;
        if (!r.marker.empty() && text.find(r.marker) == std::string::npos) continue;
        if (r.times > 0) --r.times;
        taken_ = r;
        return &taken_;
    }
    return nullptr;
}

void FakeOllamaServer::handle(QTcpSocket* s, const std::string& method, const std::string& raw_path, const QByteArray& raw) {
    const std::string path = raw_path.substr(0, raw_path.find('?'));
    const ojson body = raw.isEmpty() ? ojson() : ojson::parse(raw.constBegin(), raw.constEnd(), nullptr, false);
    {
        std::lock_guard lock(mutex_);
        seen_.push_back({method, path, body.is_discarded() || body.is_null() ? json{} : json::parse(body.dump())});
    }
    if (path.rfind("/v1/", 0) == 0) {
        openAi(s, method, path, body.is_discarded() ? ojson() : body, s->property("authorization").toByteArray().toStdString());
        return;
    }
    const std::string model = body.is_object() && body.contains("model") && body["model"].is_string()
                                  ? body["model"].get<std::string>() : "";
    const bool scripted_path = path != "/api/chat" && path != "/api/generate";
    if (const FakeRule* rule = scripted_path ? takeRule(path, model, body.is_object() ? body.dump() : "") : nullptr) {
        if (rule->behaviour == Behaviour::Drop) { s->abort(); return; }
        if (rule->behaviour == Behaviour::Malformed) { reply(s, 200, "{not json"); return; }
        if (rule->behaviour == Behaviour::Stall) return;
        if (rule->behaviour == Behaviour::Trickle) { trickle(s, false, rule->delay_ms); return; }
        if (rule->behaviour == Behaviour::Huge) { sendHuge(s, false, rule->bytes, model); return; }
        error(s, rule->status, rule->reply.empty() ? "scripted failure" : rule->reply);
        return;
    }
    const bool get = method == "GET" || method == "HEAD";
    if (path == "/" && get) { reply(s, 200, method == "HEAD" ? "" : "Ollama is running", "text/plain; charset=utf-8"); return; }
    if (path == "/api/version" && get) { reply(s, 200, line(json{{"version", kVersion}})); return; }
    if (path == "/api/tags" && get) { tags(s); return; }
    if (path == "/api/ps" && get) { ps(s); return; }
    const bool post = method == "POST";
    const bool known = path == "/api/chat" || path == "/api/generate" || path == "/api/embed" || path == "/api/show";
    if (!known || !post) {
        // Gin answers an unknown route, or a known one with the wrong method, this way.
        reply(s, 404, "404 page not found", "text/plain");
        return;
    }
    if (raw.trimmed().isEmpty()) { error(s, 400, "missing request body"); return; }
    if (body.is_discarded()) {
        // What Go's decoder says, in its words for the two usual cases.
        const json probe = json::parse(raw.constBegin(), raw.constEnd(), nullptr, false);
        (void)probe;
        error(s, 400, raw.trimmed().startsWith('{') ? "unexpected EOF" : "invalid character '" +
                          std::string(1, raw.trimmed().at(0)) + "' looking for beginning of value");
        return;
    }
    const RequestType type = path == "/api/chat" ? RequestType::Chat : path == "/api/generate" ? RequestType::Generate
                           : path == "/api/embed" ? RequestType::Embed : RequestType::Show;
    if (const auto e = decodeError(body, type)) { error(s, 400, *e); return; }
    if (type == RequestType::Show) show(s, body);
    else if (type == RequestType::Embed) embed(s, body);
    else generate(s, body, type == RequestType::Chat);
}

void FakeOllamaServer::tags(QTcpSocket* s) {
    ojson models = ojson::array();
    for (const auto& m : script_.models)
        models.push_back({{"name", m.name}, {"model", m.name}, {"modified_at", "2026-11-02T09:14:27.512311+01:00"},
                          {"size", m.size}, {"digest", m.digest}, {"details", detailsOf(m)}});
    reply(s, 200, line(ojson{{"models", models}}));
}

void FakeOllamaServer::ps(QTcpSocket* s) {
    ojson models = ojson::array();
    const auto now = std::chrono::system_clock::now();
    for (const auto& [key, l] : loaded_) {
        if (!l.pinned && l.expires <= now) continue;
        models.push_back({{"name", l.model.name}, {"model", l.model.name}, {"size", l.model.size},
                          {"digest", fullDigest(l.model.digest)}, {"details", detailsOf(l.model)},
                          {"expires_at", l.pinned ? "2318-04-11T23:47:16.854775807Z" : rfc3339(l.expires)},
                          {"size_vram", l.model.size}, {"context_length", std::min(l.model.context_length, 4096)}});
    }
    reply(s, 200, line(ojson{{"models", models}}));
}

void FakeOllamaServer::show(QTcpSocket* s, const ojson& body) {
    const std::string model = body.value("model", std::string()).empty() ? body.value("name", std::string())
                                                                          : body.value("model", std::string());
    if (model.empty()) { error(s, 400, "model is required"); return; }
    FakeModel m;
    if (!installed(model, &m)) { error(s, 404, "model '" + model + "' not found"); return; }
    const std::string family = familyOf(m);
    ojson info{{"general.architecture", family}, {"general.file_type", 15}, {"general.parameter_count", 7000000000LL},
               {"general.quantization_version", 2}, {family + ".context_length", m.context_length},
               {family + ".embedding_length", can(m, "embedding") ? 768 : 3840}};
    reply(s, 200, line(ojson{{"license", "Fake model license"},
                             {"modelfile", "# Modelfile generated by \"ollama show\"\nFROM " + m.name + "\n"},
                             {"parameters", can(m, "embedding") ? "num_ctx 8192" : "temperature 1\nstop \"<end_of_turn>\""},
                             {"template", can(m, "embedding") ? "{{ .Prompt }}" : "{{ .System }}\n{{ .Prompt }}"},
                             {"details", detailsOf(m)}, {"model_info", info}, {"capabilities", capabilitiesOf(m)},
                             {"modified_at", "2026-11-02T09:14:27.512311+01:00"}}));
}

void FakeOllamaServer::embed(QTcpSocket* s, const ojson& body) {
    const std::string model = body.value("model", std::string());
    if (model.empty()) { error(s, 404, "model '' not found"); return; }
    const ojson input = body.value("input", ojson());
    std::vector<std::string> texts;
    if (input.is_string()) {
        if (!input.get<std::string>().empty()) texts.push_back(input.get<std::string>());
    } else if (input.is_array()) {
        for (const auto& t : input) {
            if (!t.is_string()) { error(s, 400, "invalid input type"); return; }
            texts.push_back(t.get<std::string>());
        }
    } else if (!input.is_null()) {
        error(s, 400, "invalid input type");
        return;
    }
    FakeModel m;
    if (!installed(model, &m)) { error(s, 404, "model '" + model + "' not found"); return; }
    if (const auto e = optionsError(body.value("options", ojson()))) { error(s, 500, *e); return; }
    load(m, keepAliveSeconds(body.value("keep_alive", ojson()), 300));
    ojson vectors = ojson::array();
    for (const auto& t : texts) vectors.push_back(fakeEmbedding(t));
    reply(s, 200, line(ojson{{"model", model}, {"embeddings", vectors}, {"total_duration", 14143917},
                             {"load_duration", 1019500}, {"prompt_eval_count", static_cast<int>(texts.size() * 8)}}));
}

// /api/chat and /api/generate: one way of answering, two shapes of reply line.
void FakeOllamaServer::generate(QTcpSocket* s, const ojson& body, bool chat) {
    const std::string model = body.value("model", std::string());
    if (model.empty()) { error(s, 400, "model is required"); return; }
    FakeModel m;
    if (!installed(model, &m)) { error(s, 404, "model \"" + model + "\" not found, try pulling it first"); return; }

    const bool thinks = can(m, "thinking");
    const ojson think = body.value("think", ojson());
    const bool think_asked = think.is_string() || (think.is_boolean() && think.get<bool>());
    if (think_asked && !thinks) { error(s, 400, "\"" + model + "\" does not support thinking"); return; }
    const bool thinking = thinks && !(think.is_boolean() && !think.get<bool>());
    if (!can(m, "completion")) {
        error(s, 400, "\"" + model + "\" does not support " + (chat ? "chat" : "generate"));
        return;
    }
    if (const auto e = optionsError(body.value("options", ojson()))) { error(s, 500, *e); return; }

    // The messages as the default replies read them (a generate request is one user turn).
    json messages = json::array();
    if (chat) {
        messages = json::parse(body.value("messages", ojson::array()).dump());
        if (messages.is_null()) messages = json::array();
    } else {
        if (!body.value("system", std::string()).empty()) messages.push_back({{"role", "system"}, {"content", body["system"]}});
        json user{{"role", "user"}, {"content", body.value("prompt", std::string())}};
        if (body.contains("images") && body["images"].is_array()) user["images"] = json::parse(body["images"].dump());
        messages.push_back(user);
    }
    bool images = false;
    for (const auto& msg : messages)
        if (msg.is_object() && msg.contains("images") && msg["images"].is_array() && !msg["images"].empty()) images = true;
    if (images && !can(m, "vision")) { error(s, 400, "this model does not support image input"); return; }
    const ojson format = body.value("format", ojson());
    if (const auto e = formatError(format)) { error(s, 500, *e); return; }

    const ojson keep = body.value("keep_alive", ojson());
    const double keep_alive = keepAliveSeconds(keep, 300);
    const bool empty = chat ? messages.empty() : body.value("prompt", std::string()).empty() && !images;
    const bool stream = body.value("stream", true);
    const std::string reply_key = chat ? "message" : "response";
    auto shaped = [chat, model](ojson j, const std::string& content, const std::string& thought) {
        ojson out{{"model", model}, {"created_at", nowText()}};
        if (chat) {
            ojson msg{{"role", "assistant"}, {"content", content}};
            if (!thought.empty()) msg["thinking"] = thought;
            out["message"] = msg;
        } else {
            out["response"] = content;
            if (!thought.empty()) out["thinking"] = thought;
        }
        for (auto it = j.begin(); it != j.end(); ++it) out[it.key()] = *it;
        return out;
    };
    if (empty) {
        // An empty request loads (or, with keep_alive 0, unloads) the model and says so.
        const int wait = load(m, keep_alive);
        const bool unload = keep.is_number() ? keep.get<double>() == 0 : keep.is_string() && keepAliveSeconds(keep, 1) == 0;
        const QByteArray text = line(shaped(ojson{{"done", true}, {"done_reason", unload ? "unload" : "load"}}, "", ""));
        QPointer<QTcpSocket> sp(s);
        QTimer::singleShot(wait, this, [this, sp, text] { if (sp) reply(sp, 200, text); });
        return;
    }

    const std::string path = chat ? "/api/chat" : "/api/generate";
    const FakeRule* rule = takeRule(path, model, body.dump());
    const Behaviour behaviour = rule ? rule->behaviour : Behaviour::Reply;
    FakeReply answer = defaultChatReply(model, messages);
    if (rule && !rule->reply.empty()) answer.content = rule->reply;
    if (rule && !rule->thinking.empty()) answer.thinking = rule->thinking;
    // A thinking model puts its reasoning into its own field, unless told not to think.
    if (thinks) {
        const auto open = answer.content.find("<think>"), close = answer.content.find("</think>");
        if (open != std::string::npos && close != std::string::npos && close > open) {
            if (answer.thinking.empty()) answer.thinking = answer.content.substr(open + 7, close - open - 7);
            std::string rest = answer.content.substr(close + 8);
            while (!rest.empty() && std::isspace(static_cast<unsigned char>(rest.front()))) rest.erase(rest.begin());
            answer.content = answer.content.substr(0, open) + rest;
        }
        if (!thinking) answer.thinking.clear();
    }
    // Constrained decoding: with a schema the answer is JSON that validates, in the schema's
    // key order; with "json" it is a JSON value.
    // A scripted reply is sent as the test wrote it, schema or not: it stands for what a model
    // wrote where the schema could not forbid it (a reply the stage's own checks must catch).
    const bool scripted = rule && !rule->reply.empty();
    if (!scripted && (format.is_object() || (format.is_string() && format.get<std::string>() == "json"))) {
        ojson value = ojson::parse(answer.content, nullptr, false);
        if (value.is_discarded()) value = ojson{{"response", answer.content}};
        if (format.is_object()) value = conformToSchema(value, format);
        answer.content = value.dump();
    }
    const int delay = (rule ? rule->delay_ms : 0);
    const int status = rule ? rule->status : 500;
    const int wait = load(m, keep_alive);

    if (behaviour == Behaviour::Drop) { s->abort(); return; }
    if (behaviour == Behaviour::Trickle) { trickle(s, true, delay); return; }
    if (behaviour == Behaviour::Huge) { sendHuge(s, true, rule->bytes, model); return; }
    if (behaviour == Behaviour::Http) {
        error(s, status, rule->reply.empty() ? "scripted server error" : rule->reply);
        return;
    }
    // Split the content into word groups, one stream line each.
    std::vector<std::string> pieces;
    {
        std::istringstream in(answer.content);
        std::string word, piece;
        int n = 0;
        while (std::getline(in, word, ' ')) {
            piece += (piece.empty() ? "" : " ") + word;
            if (++n % std::max(1, script_.chunk_words) == 0) { pieces.push_back(piece + " "); piece.clear(); }
        }
        if (!piece.empty()) pieces.push_back(piece);
    }
    const int prompt_tokens = promptTokenCount(m, messages);
    auto chunk = [shaped](const std::string& text, const std::string& thought = {}) {
        return line(shaped(ojson{{"done", false}}, text, thought));
    };
    ojson final_fields{{"done", true}, {"done_reason", "stop"}};
    if (!chat) final_fields["context"] = ojson::array({1, 2, 3});
    final_fields["total_duration"] = 1200000000LL + wait * 1000000LL;
    final_fields["load_duration"] = 200000000LL + wait * 1000000LL;
    final_fields["prompt_eval_count"] = prompt_tokens;
    final_fields["prompt_eval_duration"] = 300000000;
    final_fields["eval_count"] = static_cast<int>(pieces.size() * 4);
    final_fields["eval_duration"] = 700000000;

    QPointer<QTcpSocket> sp(s);
    if (!stream && (behaviour == Behaviour::Reply || behaviour == Behaviour::SlowFirst)) {
        const QByteArray whole = line(shaped(final_fields, answer.content, answer.thinking));
        QTimer::singleShot(wait + (behaviour == Behaviour::SlowFirst ? delay : 0), this,
                           [this, sp, whole] { if (sp) reply(sp, 200, whole); });
        return;
    }
    const QByteArray final_line = line(shaped(final_fields, "", ""));
    auto run = [this, sp, pieces, chunk, final_line, behaviour, answer]() {
        if (!sp) return;
        sendStreamHead(sp);
        if (behaviour == Behaviour::Malformed) {
            sendChunk(sp, chunk(pieces.empty() ? "" : pieces.front()));
            sendChunk(sp, "{\"model\": \"oops\", this is not json\n");
            endStream(sp);
            responded(sp);
            return;
        }
        if (behaviour == Behaviour::Stall) {
            sendChunk(sp, chunk(pieces.empty() ? "" : pieces.front()));
            return;  // and never another byte
        }
        if (behaviour == Behaviour::Cut) {
            sendChunk(sp, chunk(pieces.empty() ? "" : pieces.front()));
            sp->flush();
            sp->disconnectFromHost();  // sends what was written, then closes: no final chunk
            return;
        }
        if (!answer.thinking.empty()) sendChunk(sp, chunk("", answer.thinking));
        for (std::size_t i = 0; i < pieces.size(); ++i) {
            if (behaviour == Behaviour::ErrorMidStream && i == std::min<std::size_t>(1, pieces.size() - 1)) {
                sendChunk(sp, line(json{{"error", "an error was encountered while running the model: out of memory"}}));
                endStream(sp);
                responded(sp);
                return;
            }
            sendChunk(sp, chunk(pieces[i]));
        }
        if (behaviour == Behaviour::ErrorMidStream)
            sendChunk(sp, line(json{{"error", "an error was encountered while running the model"}}));
        else
            sendChunk(sp, final_line);
        endStream(sp);
        responded(sp);
    };
    const int first = wait + (behaviour == Behaviour::SlowFirst ? delay : 0);
    if (first > 0) QTimer::singleShot(first, s, run);
    else run();
}

}  // namespace sitewalk::test

namespace sitewalk::test {

void FakeOllamaServer::setApiKey(std::string key) { api_key_ = std::move(key); }

// The OpenAI-compatible routes, as vLLM answers them (fake_openai.hpp); chat replies come from
// the same default replies and scripted rules as /api/chat (rules match the path /api/chat).
void FakeOllamaServer::openAi(QTcpSocket* s, const std::string& method, const std::string& path, const ojson& ordered,
                              const std::string& authorization) {
    const json body = ordered.is_null() ? json() : json::parse(ordered.dump());
    const auto send = [this, s](const FakeHttpAnswer& a) { reply(s, a.status, line(a.body)); };
    if (!authorized(api_key_, authorization)) {
        reply(s, 401, line(json{{"error", {{"message", "Unauthorized"}, {"type", "invalid_request_error"}}}}));
        return;
    }
    if (path == "/v1/models" && method == "GET") {
        reply(s, 200, line(modelsList(script_.models)));
        return;
    }
    if (path == "/v1/embeddings" && method == "POST") {
        send(embeddingsReply(body, script_.models));
        return;
    }
    if (path != "/v1/chat/completions" || method != "POST") {
        reply(s, 404, line(json{{"detail", "Not Found"}}));
        return;
    }
    if (const auto refused = checkChatCompletions(body, script_.models)) {
        send(*refused);
        return;
    }
    const std::string model = body["model"];
    const json messages = ollamaShapedMessages(body["messages"]);
    const FakeRule* rule = takeRule("/api/chat", model, body.dump());
    const Behaviour behaviour = rule ? rule->behaviour : Behaviour::Reply;
    FakeReply reply = defaultChatReply(model, messages);
    if (rule && !rule->reply.empty()) reply.content = rule->reply;
    if (rule && !rule->thinking.empty()) reply.thinking = rule->thinking;
    // Structured output as vLLM's guided decoding gives it: JSON that follows the schema, in its
    // key order (a scripted reply is sent as written, as in /api/chat).
    const std::string format = body.contains("response_format") ? body["response_format"].value("type", std::string{}) : "";
    if (!(rule && !rule->reply.empty()) && (format == "json_schema" || format == "json_object")) {
        ojson value = ojson::parse(reply.content, nullptr, false);
        if (value.is_discarded()) value = ojson{{"response", reply.content}};
        if (format == "json_schema") value = conformToSchema(value, ordered["response_format"]["json_schema"]["schema"]);
        reply.content = value.dump();
    }
    if (behaviour == Behaviour::Drop) { s->abort(); return; }
    if (behaviour == Behaviour::Http) {
        send(openAiError(rule->status, rule->reply.empty() ? "scripted server error" : rule->reply));
        return;
    }
    std::vector<std::string> pieces;
    for (std::size_t at = 0; at < reply.content.size(); at += 24) pieces.push_back(reply.content.substr(at, 24));
    FakeModel served;
    installed(model, &served);
    const int prompt_tokens = promptTokenCount(served, messages);
    const int completion_tokens = static_cast<int>(pieces.size() * 6);
    if (!body.value("stream", false)) {
        QPointer<QTcpSocket> sp(s);
        const auto answer = [this, sp, model, content = reply.content, thinking = reply.thinking, prompt_tokens,
                             completion_tokens] {
            if (sp) this->reply(sp, 200, line(completionReply(model, content, thinking, "stop", prompt_tokens, completion_tokens)));
        };
        if (behaviour == Behaviour::SlowFirst && rule->delay_ms > 0) QTimer::singleShot(rule->delay_ms, s, answer);
        else answer();
        return;
    }
    const bool usage = body.value("stream_options", json::object()).value("include_usage", false);
    const auto events = completionEvents(model, pieces, reply.thinking, "stop", usage, prompt_tokens, completion_tokens);
    QPointer<QTcpSocket> sp(s);
    auto run = [this, sp, events, behaviour] {
        if (!sp) return;
        sp->write("HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\n" + dateHeader() +
                  "Transfer-Encoding: chunked\r\n\r\n");
        for (std::size_t i = 0; i < events.size(); ++i) {
            if (behaviour == Behaviour::Stall && i == 2) return;  // and never another byte
            if (behaviour == Behaviour::ErrorMidStream && i == 2) {
                sendChunk(sp, sseEvent(R"({"error":{"message":"CUDA out of memory","type":"server_error"}})"));
                endStream(sp);
                responded(sp);
                return;
            }
            if (behaviour == Behaviour::Malformed && i == 2) sendChunk(sp, sseEvent("{not json"));
            sendChunk(sp, sseEvent(events[i]));
        }
        endStream(sp);
        responded(sp);
    };
    if (behaviour == Behaviour::SlowFirst && rule->delay_ms > 0) QTimer::singleShot(rule->delay_ms, s, run);
    else run();
}

}  // namespace sitewalk::test
