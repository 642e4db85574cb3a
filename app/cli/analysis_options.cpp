#include "app/cli/analysis_options.hpp"
#include "app/cli/cli_text.hpp"

#include <QCoreApplication>
#include <algorithm>

#include "ai/ollama/ollama_config.hpp"
#include "ai/serving/server_list.hpp"
#include "app/common/user_paths.hpp"
#include "core/types/secret_file.hpp"

namespace sitewalk::cli {


void addAnalysisOptions(QCommandLineParser& p) {
    p.addOption({"endpoint", tr("The Ollama server (default http://127.0.0.1:11434)."), "URL", "http://127.0.0.1:11434"});
    p.addOption({"protocol", tr("The endpoint's API: ollama (default), or openai for an OpenAI-compatible engine "
                                "(vLLM, llama.cpp's llama-server, LM Studio, TGI)."), "API", "ollama"});
    p.addOption({"server", tr("Use this server of the servers file instead of --endpoint: its address, API, "
                              "capacity and kept API key (see 'sitewalk-cli servers')."), "NAME"});
    p.addOption({"servers", tr("Use the servers of this file, each stage those it names (see 'sitewalk-cli "
                               "servers'); with --server, the file it reads (default: %1).").arg(app::serversFile()), "FILE"});
    p.addOption({"models", tr("Models for B1,B2,B3,B4, comma-separated, or caption=..,rules=..,assess=..,report=.. "
                              "(default gemma3:12b,llama3.3,gemma3:12b,deepseek-r1)."), "LIST"});
    p.addOption({"format", tr("Report format: formal, checklist or log (default formal)."), "FORMAT", "formal"});
    p.addOption({"threshold", tr("Severity from which a frame is unsafe (1-5, default 4)."), "N", "4"});
    p.addOption({"hold-isolated", tr("Hold a lone unsafe frame between safe ones for review instead of reporting it.")});
    p.addOption({"all-frames", tr("Analyse every frame (no skipping of near-duplicate views).")});
    p.addOption({"first-token-timeout", tr("Seconds to wait for a model's first token (default 60)."), "S", "60"});
    p.addOption({"first-load-timeout", tr("Seconds to wait for the first token of a model's first request, while "
                                          "Ollama loads it (default 300)."), "S", "300"});
    p.addOption({"in-flight", tr("Requests to Ollama at once (default 2)."), "N", "2"});
}

std::optional<QString> readAnalysisOptions(const QCommandLineParser& p, ai::stages::SessionOptions& out) {
    out.ollama.endpoint = QUrl(p.value("endpoint"));
    if (const auto problem = ai::ollama::endpointProblem(out.ollama.endpoint)) return *problem;
    const auto protocol = ai::ollama::protocolFromString(p.value("protocol").toStdString());
    if (!protocol) return tr("--protocol takes ollama or openai.");
    out.ollama.protocol = *protocol;
    if (p.isSet("models")) {
        const QStringList parts = p.value("models").split(',', Qt::SkipEmptyParts);
        auto& m = out.settings.models;
        if (!parts.isEmpty() && parts[0].contains('=')) {
            for (const QString& part : parts) {
                const QString key = part.section('=', 0, 0).trimmed().toLower();
                const std::string value = part.section('=', 1).trimmed().toStdString();
                if (key == "caption" || key == "b1") m.caption = value;
                else if (key == "rules" || key == "b2") m.rules = value;
                else if (key == "assess" || key == "b3") m.assess = value;
                else if (key == "report" || key == "b4") m.report = value;
                else return tr("--models: unknown stage '%1' (use caption, rules, assess, report).").arg(key);
            }
        } else if (parts.size() == 4) {
            m.caption = parts[0].trimmed().toStdString();
            m.rules = parts[1].trimmed().toStdString();
            m.assess = parts[2].trimmed().toStdString();
            m.report = parts[3].trimmed().toStdString();
        } else {
            return tr("--models takes four models (B1,B2,B3,B4) or stage=model pairs.");
        }
    }
    const auto format = core::fromString<core::ReportFormat>(p.value("format").toStdString());
    if (!format) return tr("--format must be formal, checklist or log.");
    out.settings.report_format = *format;
    bool ok = false;
    const int threshold = p.value("threshold").toInt(&ok);
    if (!ok || threshold < 1 || threshold > 5) return tr("--threshold takes a severity from 1 to 5.");
    out.settings.severity.default_threshold = threshold;
    out.settings.fusion.hold_isolated = p.isSet("hold-isolated");
    out.settings.frame_selection = !p.isSet("all-frames");
    // An hour is far beyond a first model load; the bound also keeps the milliseconds in an int.
    const int timeout = p.value("first-token-timeout").toInt(&ok);
    if (!ok || timeout < 1 || timeout > 3600)
        return tr("--first-token-timeout takes a number of seconds from 1 to 3600 (an hour).");
    out.ollama.first_token_timeout_ms = timeout * 1000;
    const int load_timeout = p.value("first-load-timeout").toInt(&ok);
    if (!ok || load_timeout < 1 || load_timeout > 3600)
        return tr("--first-load-timeout takes a number of seconds from 1 to 3600 (an hour).");
    out.ollama.first_load_timeout_ms = std::max(load_timeout, timeout) * 1000;
    const int in_flight = p.value("in-flight").toInt(&ok);
    if (!ok || in_flight < 1 || in_flight > 16) return tr("--in-flight takes a number from 1 to 16.");
    out.ollama.max_in_flight = in_flight;
    out.settings.max_frames_in_flight = in_flight;
    if (p.isSet("server") || p.isSet("servers")) {
        if (p.isSet("endpoint") || p.isSet("protocol"))
            return tr("--server and --servers take the addresses and APIs from the servers file: leave out "
                      "--endpoint and --protocol.");
        const QString file = p.isSet("servers") ? p.value("servers") : app::serversFile();
        const auto read = ai::serving::ServerList::fromFile(file.toStdString());
        if (const auto* problem = std::get_if<QString>(&read)) return *problem;
        const auto& list = std::get<ai::serving::ServerList>(read);
        if (list.servers.empty()) return tr("The servers file %1 lists no server; add one.").arg(file);
        out.keys_dir = app::apiKeysDir().toStdString();
        if (p.isSet("server")) {
            // One server of the file for every stage.
            const std::string name = p.value("server").toStdString();
            const ai::serving::ModelServer* server = list.find(name);
            if (!server) return tr("--server: the servers file %1 has no server named '%2'.").arg(file, p.value("server"));
            out.ollama.endpoint = server->url;
            out.ollama.protocol = server->protocol;
            if (!p.isSet("in-flight"))
                out.ollama.max_in_flight = out.settings.max_frames_in_flight = std::min(16, server->capacity);
            if (const auto key = core::readSecretFile(ai::serving::apiKeyFile(out.keys_dir, name)))
                out.ollama.api_key = QByteArray::fromStdString(*key);
        } else {
            // Every stage its servers: enough frames in flight to keep every slot busy.
            out.servers = list;
            if (!p.isSet("in-flight")) {
                int capacity = 0;
                for (const auto& s : list.servers) capacity += s.capacity;
                out.settings.max_frames_in_flight = std::clamp(capacity, 1, ai::serving::kMaxServerCapacity);
            }
        }
    }
    return std::nullopt;
}

}  // namespace sitewalk::cli
