#include "ai/ollama/ollama_client.hpp"

#include <QElapsedTimer>
#include <QHostAddress>
#include <QLoggingCategory>
#include <QNetworkAccessManager>
#include <QNetworkProxy>
#include <QNetworkReply>
#include <QNetworkRequest>
#include <QTimer>
#include <algorithm>
#include <cctype>
#include <memory>

#include "ai/ollama/ndjson_splitter.hpp"
#include "ai/ollama/ollama_json.hpp"
#include "ai/openai/openai_json.hpp"
#include "ai/openai/sse_splitter.hpp"

Q_LOGGING_CATEGORY(lcOllama, "sitewalk.ai.ollama")

namespace sitewalk::ai::ollama {

using nlohmann::json;

struct OllamaClient::Job {
    RequestId id = 0;
    bool post = true;
    QByteArray path;
    QByteArray body;
    bool streaming = false;
    std::string model;
    std::function<CallStatus(const json&)> on_line;   // streaming: each object in order
    std::function<void()> on_restart;                 // before a retry: forget partial state
    std::function<void(const CallStatus&, const json&)> on_done;

    QNetworkReply* reply = nullptr;
    QTimer* timer = nullptr;
    QTimer* deadline = nullptr;   // the whole call, retries included
    bool deadline_passed = false;
    qint64 received = 0;          // reply bytes of this attempt
    NdjsonSplitter splitter;
    bool sse = false;             // an OpenAI-compatible stream: server-sent events, "[DONE]" last
    openai::SseSplitter events;
    QByteArray buffer;
    bool got_bytes = false;
    bool saw_done = false;
    bool cancelled = false;
    ErrorKind abort_kind = ErrorKind::None;
    CallStatus line_status;
    QElapsedTimer total_clock;
    QElapsedTimer attempt_clock;
    double first_byte_ms = 0;
    int attempts = 0;
    int timeouts = 0;             // attempts that got no first byte in time
    int first_token_ms = 0;       // this attempt's first-token time-out
};

// The stream's JSON objects in `bytes` (and, `at_end`, the unterminated rest), for either
// framing: NDJSON lines (Ollama), or the data of server-sent events (OpenAI-compatible), whose
// "[DONE]" marks the end where Ollama sends "done": true. Sets `saw_done` at the end marker.
static std::vector<NdjsonSplitter::Line> streamLines(bool sse, NdjsonSplitter& lines, openai::SseSplitter& events,
                                                     const QByteArray& bytes, bool at_end, bool& saw_done) {
    std::vector<NdjsonSplitter::Line> out;
    if (!sse) {
        out = lines.feed(bytes);
        if (at_end)
            for (auto& l : lines.finish()) out.push_back(std::move(l));
        for (const auto& l : out)
            if (l.valid && l.value.is_object() && l.value.value("done", false)) saw_done = true;
        return out;
    }
    std::vector<QByteArray> data = events.feed(bytes);
    if (at_end)
        for (auto& d : events.finish()) data.push_back(std::move(d));
    for (const QByteArray& d : data) {
        if (openai::isDoneMarker(d)) {
            saw_done = true;
            continue;
        }
        NdjsonSplitter::Line l;
        l.text = d;
        l.value = json::parse(d.constBegin(), d.constEnd(), nullptr, false);
        l.valid = !l.value.is_discarded();
        if (!l.valid) l.value = nullptr;
        out.push_back(std::move(l));
    }
    return out;
}

static std::string pullMessage(const std::string& model) {
    return "The model " + model + " is not installed in Ollama; run: ollama pull " + model;
}

static std::string duration(int ms) {
    return ms >= 120'000 ? std::to_string(ms / 60'000) + " min" : std::to_string(std::max(1, ms / 1000)) + " s";
}

// How the messages name the server and what they advise: Ollama's own advice only for Ollama.
struct ServerWords {
    std::string who, whose, who_in_text;  // "Ollama", "Ollama's"; "Ollama" / "the model server" mid-sentence
    std::string check;                    // what to look at when it misbehaves
    std::string shows_loaded;             // what shows the loaded models
    std::string not_running;              // said after "Nothing answers at <where>"
    std::string start_again;              // said after "It may have stopped: <check>"
    std::string what_it_is;               // the kind of server the endpoint should be
};

static const ServerWords& wordsFor(Protocol protocol) {
    static const ServerWords ollama{"Ollama", "Ollama's", "Ollama", "check it with ollama ps", "ollama ps",
                                    ". Is Ollama running? Start it with: ollama serve",
                                    ", or start it again with: ollama serve", "an Ollama server."};
    static const ServerWords openai{"The model server", "The model server's", "the model server", "check the server's log",
                                    "the server's log", ". Is the model server (vLLM, llama-server, ...) running there?",
                                    ", or start it again.", "an OpenAI-compatible model server."};
    return protocol == Protocol::OpenAi ? openai : ollama;
}

static CallStatus tooLarge(const OllamaConfig& c) {
    CallStatus st;
    st.kind = ErrorKind::Malformed;
    const ServerWords& w = wordsFor(c.protocol);
    st.error = w.whose + " reply passed " + std::to_string(std::max<qint64>(1, c.max_reply_bytes >> 20)) +
               " MB, far more than any answer SiteWalk asks for, so it was dropped. Check that the endpoint is " +
               w.what_it_is;
    return st;
}

static std::string deadlineMessage(const OllamaConfig& c) {
    if (c.protocol == Protocol::OpenAi)
        return "The model server took more than " + duration(c.call_deadline_ms) +
               " for one request, so it was stopped. A server that answers this slowly is overloaded: check "
               "its log, or choose a smaller model.";
    return "Ollama took more than " + duration(c.call_deadline_ms) +
           " for one request, so it was stopped. A server that answers this slowly is overloaded "
           "or is not Ollama: check it (ollama ps), or choose a smaller model.";
}

OllamaClient::OllamaClient(OllamaConfig config, QObject* parent)
    : QObject(parent), config_(std::move(config)), net_(new QNetworkAccessManager(this)) {
    config_.max_in_flight = std::max(1, config_.max_in_flight);
    // A time-out of 0 or less would start no timer at all: wait for ever. Never that.
    config_.first_token_timeout_ms = std::max(1, config_.first_token_timeout_ms);
    config_.first_load_timeout_ms = std::max(config_.first_token_timeout_ms, config_.first_load_timeout_ms);
    config_.idle_timeout_ms = std::max(1, config_.idle_timeout_ms);
    config_.call_deadline_ms = std::max(1, config_.call_deadline_ms);
    config_.max_reply_bytes = std::max<qint64>(1, config_.max_reply_bytes);
    QHostAddress host;
    const bool loopback = config_.endpoint.host() == QLatin1String("localhost") ||
                          (host.setAddress(config_.endpoint.host()) && host.isLoopback());
    if (loopback) net_->setProxy(QNetworkProxy::NoProxy);  // a local server is never behind a proxy
    if (const auto warning = endpointWarning(config_.endpoint)) qCWarning(lcOllama) << *warning;
}

OllamaClient::~OllamaClient() {
    for (auto& [id, job] : active_) {
        if (job->reply) {
            job->reply->disconnect(this);
            job->reply->abort();
            delete job->reply;
        }
    }
}

RequestId OllamaClient::submit(std::unique_ptr<Job> job) {
    job->id = next_id_++;
    const RequestId id = job->id;
    pending_.push_back(std::move(job));
    pump();
    return id;
}

void OllamaClient::pump() {
    while (!pending_.empty() && static_cast<int>(active_.size()) < config_.max_in_flight) {
        std::unique_ptr<Job> job = std::move(pending_.front());
        pending_.pop_front();
        Job& ref = *job;
        ref.timer = new QTimer(this);
        ref.timer->setSingleShot(true);
        const RequestId id = ref.id;
        connect(ref.timer, &QTimer::timeout, this, [this, id] { onTimer(id); });
        ref.deadline = new QTimer(this);
        ref.deadline->setSingleShot(true);
        connect(ref.deadline, &QTimer::timeout, this, [this, id] { onDeadline(id); });
        ref.deadline->start(config_.call_deadline_ms);
        ref.total_clock.start();
        active_.emplace(id, std::move(job));
        startAttempt(ref);
    }
}

void OllamaClient::startAttempt(Job& job) {
    ++job.attempts;
    job.got_bytes = false;
    job.saw_done = false;
    job.abort_kind = ErrorKind::None;
    job.line_status = {};
    job.received = 0;
    job.buffer.clear();
    job.splitter = NdjsonSplitter{};
    job.events = openai::SseSplitter{};
    if (job.attempts > 1 && job.on_restart) job.on_restart();

    QUrl url = config_.endpoint;
    url.setPath(url.path().chopped(url.path().endsWith('/') ? 1 : 0) + QString::fromLatin1(job.path));
    QNetworkRequest request(url);
    request.setHeader(QNetworkRequest::ContentTypeHeader, QByteArrayLiteral("application/json"));
    request.setRawHeader("Accept", !job.streaming ? "application/json" : job.sse ? "text/event-stream" : "application/x-ndjson");
    if (!config_.api_key.isEmpty()) request.setRawHeader("Authorization", "Bearer " + config_.api_key);
    request.setAttribute(QNetworkRequest::Http2AllowedAttribute, false);
    job.attempt_clock.start();
    job.reply = job.post ? net_->post(request, job.body) : net_->get(request);
    // Drained on every readyRead; the bound keeps Qt from reading far ahead of the size check.
    job.reply->setReadBufferSize(1 << 20);
    const RequestId id = job.id;
    connect(job.reply, &QNetworkReply::readyRead, this, [this, id] { onReadyRead(id); });
    connect(job.reply, &QNetworkReply::finished, this, [this, id] { onFinished(id); });
    // Until a model has answered once, Ollama may still be loading it before the first token.
    const bool cold = !job.model.empty() && !warm_models_.count(canonicalModelName(job.model));
    job.first_token_ms = cold ? config_.first_load_timeout_ms : config_.first_token_timeout_ms;
    job.timer->start(job.first_token_ms);
}

void OllamaClient::onReadyRead(RequestId id) {
    const auto it = active_.find(id);
    if (it == active_.end() || !it->second->reply) return;
    Job& job = *it->second;
    if (!job.got_bytes) {
        job.got_bytes = true;
        job.first_byte_ms = static_cast<double>(job.attempt_clock.nsecsElapsed()) / 1e6;
        // A first byte of a successful reply means the model is loaded now.
        if (!job.model.empty() && job.reply->attribute(QNetworkRequest::HttpStatusCodeAttribute).toInt() < 400)
            warm_models_.insert(canonicalModelName(job.model));
    }
    job.timer->start(config_.idle_timeout_ms);
    const QByteArray bytes = job.reply->readAll();
    job.received += bytes.size();
    if (job.received > config_.max_reply_bytes) {
        job.line_status = tooLarge(config_);
        job.reply->abort();  // may finish the job synchronously: touch nothing after this
        return;
    }
    const int http = job.reply->attribute(QNetworkRequest::HttpStatusCodeAttribute).toInt();
    if (!job.streaming || http >= 400) {
        job.buffer.append(bytes);
        return;
    }
    for (const auto& line : streamLines(job.sse, job.splitter, job.events, bytes, false, job.saw_done)) {
        CallStatus st;
        if (!line.valid) {
            st.kind = ErrorKind::Malformed;
            st.error = "The model server sent a reply line that is not JSON: " + line.text.left(200).toStdString();
        } else {
            st = job.on_line(line.value);
        }
        if (!st.ok()) {
            job.line_status = st;
            job.reply->abort();  // may finish the job synchronously: touch nothing after this
            return;
        }
    }
}

void OllamaClient::onTimer(RequestId id) {
    const auto it = active_.find(id);
    if (it == active_.end() || !it->second->reply) return;
    Job& job = *it->second;
    job.abort_kind = job.got_bytes ? ErrorKind::Stalled : ErrorKind::Timeout;
    if (!job.got_bytes) ++job.timeouts;
    job.reply->abort();
}

void OllamaClient::onDeadline(RequestId id) {
    const auto it = active_.find(id);
    if (it == active_.end()) return;
    Job& job = *it->second;
    job.deadline_passed = true;
    if (job.reply) {
        job.reply->abort();
        return;
    }
    CallStatus st;  // between attempts, waiting for a retry
    st.kind = ErrorKind::Timeout;
    st.error = deadlineMessage(config_);
    st.attempts = job.attempts;
    complete(id, st);
}

bool OllamaClient::retryable(const CallStatus& s, int timeouts) const {
    return s.kind == ErrorKind::Connection || s.kind == ErrorKind::Stalled || s.kind == ErrorKind::Interrupted ||
           (s.kind == ErrorKind::Timeout && timeouts == 1) || (s.kind == ErrorKind::Http && s.http_status >= 500);
}

void OllamaClient::onFinished(RequestId id) {
    const auto it = active_.find(id);
    if (it == active_.end() || !it->second->reply) return;
    Job& job = *it->second;
    QNetworkReply* reply = job.reply;
    job.reply = nullptr;
    job.timer->stop();
    reply->disconnect(this);
    reply->deleteLater();

    CallStatus st;
    st.http_status = reply->attribute(QNetworkRequest::HttpStatusCodeAttribute).toInt();
    const QNetworkReply::NetworkError net_error = reply->error();
    const QString net_text = reply->errorString();
    const QByteArray rest = reply->isOpen() ? reply->readAll() : QByteArray();  // after the last readyRead
    job.received += rest.size();
    if (job.received > config_.max_reply_bytes && job.line_status.ok()) job.line_status = tooLarge(config_);
    json body;
    const bool oa = config_.protocol == Protocol::OpenAi;
    const ServerWords& words = wordsFor(config_.protocol);
    const std::string& who = words.who;
    const std::string& whose = words.whose;
    const std::string& check = words.check;
    if (job.deadline_passed) {
        st.kind = ErrorKind::Timeout;
        st.error = deadlineMessage(config_);
    } else if (job.abort_kind == ErrorKind::Timeout) {
        st.kind = ErrorKind::Timeout;
        st.error = job.first_token_ms > config_.first_token_timeout_ms
                       ? who + " sent nothing for " + duration(job.first_token_ms) + " while loading " + job.model +
                             ". Check that the model fits the machine (" + words.shows_loaded +
                             " shows what is loaded), or raise the first-load time-out."
                       : who + " sent nothing for " + duration(job.first_token_ms) + ". The server is busy or "
                             "overloaded: " + check + ", or raise the first-token time-out.";
    } else if (job.abort_kind == ErrorKind::Stalled) {
        st.kind = ErrorKind::Stalled;
        st.error = whose + " reply stalled (nothing for " + duration(config_.idle_timeout_ms) + ").";
    } else if (job.cancelled) {
        st.kind = ErrorKind::Cancelled;
        st.error = "cancelled";
    } else if (!job.line_status.ok()) {
        st = job.line_status;
        st.http_status = reply->attribute(QNetworkRequest::HttpStatusCodeAttribute).toInt();
    } else if (st.http_status >= 400 && config_.protocol == Protocol::OpenAi) {
        job.buffer.append(rest);
        st = openai::errorStatus(st.http_status, job.buffer);
        st.error = withoutPassword(st.error, config_.endpoint);
    } else if (st.http_status >= 400) {
        job.buffer.append(rest);
        const json err = json::parse(job.buffer.constBegin(), job.buffer.constEnd(), nullptr, false);
        std::string text = err.is_object() && err.contains("error") && err["error"].is_string()
                               ? err["error"].get<std::string>()
                               : job.buffer.left(200).toStdString();
        const bool missing = !job.model.empty() && isModelNotFound(text);
        const std::string where = displayEndpoint(config_.endpoint).toStdString();
        st.kind = missing ? ErrorKind::ModelMissing : ErrorKind::Http;
        if (missing)
            st.error = pullMessage(job.model);
        else if (st.http_status == 404)
            st.error = "The server at " + where + " has no " + job.path.toStdString() + " (HTTP 404: " + text +
                       "). Check that the endpoint is an Ollama server, and update Ollama if it is an old one.";
        else if (st.http_status >= 500)
            st.error = "Ollama failed with a server error (HTTP " + std::to_string(st.http_status) + "): " + text;
        else
            st.error = "Ollama refused the request (HTTP " + std::to_string(st.http_status) + "): " + text;
    } else if (net_error != QNetworkReply::NoError) {
        const std::string where = displayEndpoint(config_.endpoint).toStdString();
        const std::string why = withoutPassword(net_text.toStdString(), config_.endpoint);
        if (job.got_bytes) {
            // The reply had started: the server is there, but the answer was cut off.
            st.kind = ErrorKind::Interrupted;
            st.error = whose + " reply was cut off part-way (" + why +
                       "). The server may have stopped or restarted: " + check + ", then run again.";
        } else if (net_error == QNetworkReply::ConnectionRefusedError) {
            st.kind = ErrorKind::Connection;
            st.error = "Nothing answers at " + where + words.not_running;
        } else if (net_error == QNetworkReply::RemoteHostClosedError) {
            st.kind = ErrorKind::Connection;
            st.error = who + " at " + where + " closed the connection without answering (" + why +
                       "). It may have stopped: " + check + words.start_again;
        } else {
            st.kind = ErrorKind::Connection;
            st.error = "Cannot reach " + words.who_in_text + " at " + where +
                       " (" + why + "). Check the address and the network.";
        }
    } else if (job.streaming) {
        bool saw_done = job.saw_done;
        for (const auto& line : streamLines(job.sse, job.splitter, job.events, rest, true, saw_done)) {
            if (!line.valid) {
                st.kind = ErrorKind::Malformed;
                st.error = "The model server sent a reply line that is not JSON: " + line.text.left(200).toStdString();
                break;
            }
            st = job.on_line(line.value);
            if (!st.ok()) break;
        }
        job.saw_done = saw_done;
        if (st.ok() && !job.saw_done) {
            st.kind = ErrorKind::Interrupted;
            st.error = whose + " reply was cut off part-way (it ended before its final line). The server may "
                       "have stopped or restarted: " + check + ", then run again.";
        }
    } else {
        job.buffer.append(rest);
        body = json::parse(job.buffer.constBegin(), job.buffer.constEnd(), nullptr, false);
        if (body.is_discarded()) {
            st.kind = ErrorKind::Malformed;
            st.error = whose + " reply was not JSON: " + job.buffer.left(200).toStdString();
            body = nullptr;
        } else if (body.is_object() && body.contains("error")) {
            const std::string text = body["error"].is_string() ? body["error"].get<std::string>() : body["error"].dump();
            const bool missing = !job.model.empty() && isModelNotFound(text);
            st.kind = missing ? ErrorKind::ModelMissing : ErrorKind::ModelError;
            st.error = missing && !oa ? pullMessage(job.model) : who + " reported: " + text;
        }
    }
    st.attempts = job.attempts;
    st.first_byte_ms = job.first_byte_ms;

    if (retryable(st, job.timeouts) && job.attempts <= config_.max_retries && !job.cancelled && !job.deadline_passed) {
        const int backoff = std::min(config_.backoff_max_ms, config_.backoff_initial_ms << std::min(job.attempts - 1, 16));
        qCInfo(lcOllama) << "retrying request" << id << "in" << backoff << "ms:" << st.error.c_str();
        emit retrying(id, job.attempts + 1, QString::fromStdString(st.error));
        QTimer::singleShot(backoff, this, [this, id] {
            const auto again = active_.find(id);
            if (again != active_.end() && !again->second->cancelled) startAttempt(*again->second);
        });
        return;
    }
    complete(id, st);
    (void)body;
}

void OllamaClient::complete(RequestId id, CallStatus status) {
    const auto it = active_.find(id);
    if (it == active_.end()) return;
    std::unique_ptr<Job> job = std::move(it->second);
    active_.erase(it);
    job->timer->deleteLater();
    job->deadline->deleteLater();
    status.total_ms = static_cast<double>(job->total_clock.nsecsElapsed()) / 1e6;
    if (!status.ok() && status.kind != ErrorKind::Cancelled)
        qCWarning(lcOllama) << "request" << id << "failed:" << status.error.c_str();
    const json body = job->streaming ? json{} :
        json::parse(job->buffer.constBegin(), job->buffer.constEnd(), nullptr, false);
    pump();
    job->on_done(status, body.is_discarded() ? json{} : body);
}

void OllamaClient::cancel(RequestId id) {
    const auto queued = std::find_if(pending_.begin(), pending_.end(), [id](const auto& j) { return j->id == id; });
    if (queued != pending_.end()) {
        std::shared_ptr<Job> job = std::move(*queued);
        pending_.erase(queued);
        QTimer::singleShot(0, this, [job] {
            CallStatus st;
            st.kind = ErrorKind::Cancelled;
            st.error = "cancelled";
            job->on_done(st, json{});
        });
        return;
    }
    const auto it = active_.find(id);
    if (it == active_.end()) return;
    Job& job = *it->second;
    job.cancelled = true;
    if (job.reply) {
        job.reply->abort();
    } else {  // waiting for a retry
        CallStatus st;
        st.kind = ErrorKind::Cancelled;
        st.error = "cancelled";
        complete(id, st);
    }
}

void OllamaClient::cancelAll() {
    std::vector<RequestId> ids;
    for (const auto& j : pending_) ids.push_back(j->id);
    for (const auto& [id, j] : active_) ids.push_back(id);
    for (RequestId id : ids) cancel(id);
}

std::string OllamaClient::digestOf(const std::string& model) const {
    for (const auto& m : known_models_)
        if (modelNameMatches(model, m.name)) return m.digest;
    return {};
}

RequestId OllamaClient::chat(const ChatRequest& request, std::function<void(const ChatResult&)> done,
                             std::function<void(const std::string&)> on_token) {
    auto job = std::make_unique<Job>();
    const bool openai = config_.protocol == Protocol::OpenAi;
    job->path = openai ? "/v1/chat/completions" : "/api/chat";
    job->body = QByteArray::fromStdString(openai ? openai::chatCompletionsBody(request)
                                                 : chatBody(request, config_.keep_alive.toStdString()));
    job->streaming = request.stream;
    job->sse = openai && request.stream;
    job->model = request.model;
    auto result = std::make_shared<ChatResult>();
    const auto fold = openai ? &openai::foldCompletionChunk : &foldChatChunk;
    job->on_line = [result, on_token, fold](const json& chunk) {
        const std::size_t before = result->content.size();
        if (!fold(chunk, *result)) return result->status;
        if (on_token && result->content.size() > before) on_token(result->content.substr(before));
        return CallStatus{};
    };
    job->on_restart = [result] { *result = ChatResult{}; };
    job->on_done = [result, done = std::move(done), streaming = request.stream, fold](const CallStatus& st,
                                                                                     const json& body) {
        if (st.ok() && !streaming) fold(body, *result);
        const ErrorKind folded = result->status.kind;
        const std::string folded_error = result->status.error;
        result->status = st;
        if (st.ok() && folded != ErrorKind::None) {
            result->status.kind = folded;
            result->status.error = folded_error;
        }
        done(*result);
    };
    return submit(std::move(job));
}

RequestId OllamaClient::tags(std::function<void(const TagsResult&)> done) {
    auto job = std::make_unique<Job>();
    job->post = false;
    const bool openai = config_.protocol == Protocol::OpenAi;
    job->path = openai ? "/v1/models" : "/api/tags";
    job->on_done = [this, openai, done = std::move(done)](const CallStatus& st, const json& body) {
        TagsResult r = !st.ok() ? TagsResult{} : openai ? servedAsInstalled(openai::parseModels(body)) : parseTags(body);
        if (!st.ok() || !r.status.ok()) {
            const ErrorKind kind = st.ok() ? r.status.kind : st.kind;
            const std::string error = st.ok() ? r.status.error : st.error;
            r.status = st;
            r.status.kind = kind;
            r.status.error = error;
        } else {
            r.status = st;
            known_models_ = r.models;
        }
        done(r);
    };
    return submit(std::move(job));
}

RequestId OllamaClient::show(const std::string& model, std::function<void(const ShowResult&)> done) {
    if (config_.protocol == Protocol::OpenAi) return showServed(model, std::move(done));
    auto job = std::make_unique<Job>();
    job->path = "/api/show";
    job->model = model;
    job->body = QByteArray::fromStdString(json{{"model", model}}.dump());
    job->on_done = [done = std::move(done)](const CallStatus& st, const json& body) {
        ShowResult r = st.ok() ? parseShow(body) : ShowResult{};
        if (!st.ok()) r.status = st;
        else { const auto k = r.status; r.status = st; r.status.kind = k.kind; r.status.error = k.error; }
        done(r);
    };
    return submit(std::move(job));
}

RequestId OllamaClient::embed(const std::string& model, const std::vector<std::string>& input,
                              std::function<void(const EmbedResult&)> done) {
    auto job = std::make_unique<Job>();
    const bool openai = config_.protocol == Protocol::OpenAi;
    job->path = openai ? "/v1/embeddings" : "/api/embed";
    job->model = model;
    job->body = QByteArray::fromStdString(openai ? openai::embeddingsBody(model, input)
                                                 : json{{"model", model}, {"input", input}}.dump());
    job->on_done = [openai, n = input.size(), done = std::move(done)](const CallStatus& st, const json& body) {
        EmbedResult r = !st.ok() ? EmbedResult{} : openai ? openai::parseEmbeddings(body, n) : parseEmbed(body);
        if (!st.ok()) r.status = st;
        else { const auto k = r.status; r.status = st; r.status.kind = k.kind; r.status.error = k.error; }
        done(r);
    };
    return submit(std::move(job));
}

// An OpenAI-compatible server's model list in the shape of Ollama's (no digests or sizes).
TagsResult OllamaClient::servedAsInstalled(const openai::ModelsResult& served) {
    TagsResult r;
    r.status = served.status;
    served_context_.clear();
    for (const auto& m : served.models) {
        r.models.push_back({m.id, std::string{}, 0});
        served_context_[m.id] = m.context_length;
    }
    return r;
}

// OpenAI-compatible servers have no /api/show: the context length comes from /v1/models
// (vLLM's max_model_len), the capabilities are not told.
RequestId OllamaClient::showServed(const std::string& model, std::function<void(const ShowResult&)> done) {
    // The list of the last /v1/models answers for the models it names (the check fetched it
    // just before); only a model not in it is asked for again.
    if (const auto it = std::find_if(served_context_.begin(), served_context_.end(),
                                     [&model](const auto& m) { return modelNameMatches(model, m.first); });
        it != served_context_.end()) {
        ShowResult r;
        r.context_length = it->second;
        QTimer::singleShot(0, this, [done = std::move(done), r] { done(r); });
        return next_id_++;
    }
    return tags([this, model, done = std::move(done)](const TagsResult& t) {
        ShowResult r;
        r.status = t.status;
        if (t.status.ok()) {
            // As the model check names them: "llama3.3" is the server's "llama3.3:latest".
            const auto it = std::find_if(served_context_.begin(), served_context_.end(),
                                         [&model](const auto& m) { return modelNameMatches(model, m.first); });
            if (it == served_context_.end()) {
                r.status.kind = ErrorKind::ModelMissing;
                r.status.error = "The model server at " + displayEndpoint(config_.endpoint).toStdString() +
                                 " does not serve " + model + " (see its /v1/models).";
            } else {
                r.context_length = it->second;
            }
        }
        done(r);
    });
}

RequestId OllamaClient::checkModels(const std::vector<std::string>& models,
                                    std::function<void(const ModelCheck&)> done) {
    return tags([models, done = std::move(done)](const TagsResult& t) { done(checkInstalled(models, t)); });
}

RequestId OllamaClient::checkModels(const std::vector<ModelNeed>& needs, std::function<void(const ModelCheck&)> done) {
    std::vector<std::string> names;
    for (const auto& n : needs)
        if (std::none_of(names.begin(), names.end(), [&](const auto& m) { return modelNameMatches(m, n.model); }))
            names.push_back(n.model);
    return tags([this, needs, names, done = std::move(done)](const TagsResult& t) {
        auto check = std::make_shared<ModelCheck>(checkInstalled(names, t));
        if (!check->status.ok()) {
            done(*check);
            return;
        }
        // One /api/show per installed model, then every need against what it shows.
        std::vector<std::string> to_show;
        for (const auto& n : names)
            if (std::find(check->missing.begin(), check->missing.end(), n) == check->missing.end()) to_show.push_back(n);
        auto shown = std::make_shared<std::map<std::string, ShowResult>>();
        auto left = std::make_shared<std::size_t>(to_show.size());
        auto finish = [needs, check, shown, done] {
            for (const auto& need : needs) {
                for (const auto& [name, r] : *shown) {
                    if (!modelNameMatches(name, need.model)) continue;
                    if (!r.status.ok() && check->status.ok()) {
                        check->status = r.status;
                        check->message += r.status.error + "\n";
                    } else if (r.status.ok()) {
                        checkCapabilities(need, r, *check);
                    }
                }
            }
            done(*check);
        };
        if (to_show.empty()) {
            finish();
            return;
        }
        for (const auto& name : to_show)
            show(name, [name, shown, left, finish](const ShowResult& r) {
                (*shown)[name] = r;
                if (--*left == 0) finish();
            });
    });
}

}  // namespace sitewalk::ai::ollama
