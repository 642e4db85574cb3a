// sitewalk-cli servers list|key: the model servers an analysis uses (ai/serving/server_list.hpp)
// and their API keys, which are kept in files of this user's (mode 0600), never in the servers
// file, the settings, a log or an export.
#include <QCommandLineParser>
#include <QFile>
#include <QFileInfo>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "ai/serving/server_list.hpp"
#include "app/cli/cli_text.hpp"
#include "app/cli/command.hpp"
#include "app/common/user_paths.hpp"
#include "core/types/secret_file.hpp"

namespace sitewalk::cli {

namespace {

namespace fs = std::filesystem;

int usage(const QString& text) {
    std::fprintf(stderr, "%s\n", qPrintable(text));
    return 2;
}

int fail(const QString& text) {
    std::fprintf(stderr, "sitewalk-cli servers: %s\n", qPrintable(text));
    return 1;
}

fs::path keyFile(const std::string& name) { return ai::serving::apiKeyFile(app::apiKeysDir().toStdString(), name); }

int runList(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(tr("Show the model servers, the stages that use each, and whether a key is kept "
                                   "for it."));
    p.addHelpOption();
    p.addOption({"servers", tr("The servers file (default: %1).").arg(app::serversFile()), "FILE"});
    p.addOption({"json", tr("Print as JSON.")});
    p.process(QStringList{"sitewalk-cli servers list"} + args);
    const QString file = p.isSet("servers") ? p.value("servers") : app::serversFile();
    if (!QFileInfo::exists(file)) {
        if (p.isSet("servers")) return fail(tr("there is no servers file %1.").arg(file));
        std::printf("%s\n", qPrintable(tr("No servers file (%1): every stage uses the one Ollama given with "
                                          "--endpoint (default http://127.0.0.1:11434).")
                                           .arg(file)));
        return 0;
    }
    const auto read = ai::serving::ServerList::fromFile(file.toStdString());
    if (const auto* problem = std::get_if<QString>(&read)) return fail(*problem);
    const auto& list = std::get<ai::serving::ServerList>(read);
    nlohmann::json out = nlohmann::json::array();
    for (const auto& s : list.servers) {
        nlohmann::json stages = nlohmann::json::array();
        for (const auto stage : {core::ModelStage::Caption, core::ModelStage::Rules, core::ModelStage::Assessment,
                                 core::ModelStage::Report, core::ModelStage::Embed}) {
            if (list.serves(stage, s.name))
                stages.push_back(ai::serving::stageKey(stage));
        }
        const fs::path key = keyFile(s.name);
        const bool has_key = core::readSecretFile(key).has_value();
        out.push_back({{"name", s.name},
                       {"url", s.url.toString(QUrl::RemovePassword).toStdString()},
                       {"protocol", ai::ollama::toString(s.protocol)},
                       {"capacity", s.capacity},
                       {"stages", stages},
                       {"has_key", has_key},
                       {"plain_http_off_machine", ai::ollama::isPlainHttpOffThisMachine(s.url)},
                       {"key_open_to_others", has_key && core::secretFileIsOpen(key)}});
    }
    if (p.isSet("json")) {
        std::printf("%s\n", jsonOutput(nlohmann::json{{"file", file.toStdString()}, {"servers", out}}).c_str());
        return 0;
    }
    std::printf("%s\n", qPrintable(tr("Model servers (%1):").arg(file)));
    for (const auto& s : out) {
        QStringList stages;
        for (const auto& st : s["stages"]) stages << QString::fromStdString(st.get<std::string>());
        std::printf("  %s  %s  %s, %s  %s  %s\n", s["name"].get<std::string>().c_str(),
                    s["url"].get<std::string>().c_str(), s["protocol"].get<std::string>().c_str(),
                    qPrintable(tr("capacity %1").arg(s["capacity"].get<int>())),
                    qPrintable(tr("stages: %1").arg(stages.join(", "))),
                    qPrintable(s["has_key"].get<bool>() ? tr("key kept") : tr("no key")));
        if (ai::ollama::isPlainHttpOffThisMachine(QUrl(QString::fromStdString(s["url"].get<std::string>()))))
            std::printf("    %s\n", qPrintable(tr("Warning: this server is another machine reached over plain HTTP: "
                                                  "camera frames and site descriptions would travel unencrypted. "
                                                  "Use https:// (or a tunnel) for it.")));
        if (s["key_open_to_others"].get<bool>())
            std::printf("    %s\n", qPrintable(tr("Warning: other users can read this key's file; set it again with "
                                                  "'sitewalk-cli servers key' to make it private.")));
    }
    return 0;
}

int runKey(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(tr("Keep the API key of a model server (an OpenAI-compatible engine started with "
                                   "--api-key, or a proxy in front of Ollama). It is sent as a bearer token and "
                                   "kept in %1, readable by you only.")
                                    .arg(app::apiKeysDir()));
    p.addHelpOption();
    p.addPositionalArgument("NAME", tr("The server's name in the servers file."));
    p.addOption({"from-file", tr("Read the key from this file."), "FILE"});
    p.addOption({"stdin", tr("Read the key from standard input (one line).")});
    p.addOption({"clear", tr("Forget the server's key.")});
    p.process(QStringList{"sitewalk-cli servers key"} + args);
    const int sources = int(p.isSet("from-file")) + int(p.isSet("stdin")) + int(p.isSet("clear"));
    if (p.positionalArguments().size() != 1 || sources != 1)
        return usage(tr("sitewalk-cli servers key: give the server's name and one of --from-file FILE, --stdin or "
                        "--clear. See --help."));
    const std::string name = p.positionalArguments()[0].toStdString();
    if (!ai::serving::validServerName(name))
        return usage(tr("sitewalk-cli servers key: '%1' is not a server name (letters, digits, dots, dashes, "
                        "underscores).")
                         .arg(p.positionalArguments()[0]));
    const fs::path file = keyFile(name);
    if (p.isSet("clear")) {
        std::error_code ec;
        fs::remove(file, ec);
        std::printf("%s\n", qPrintable(tr("The key of %1 is forgotten.").arg(QString::fromStdString(name))));
        return 0;
    }
    QByteArray key;
    if (p.isSet("stdin")) {
        std::string line;
        std::getline(std::cin, line);
        key = QByteArray::fromStdString(line);
    } else {
        QFile f(p.value("from-file"));
        if (!f.open(QIODevice::ReadOnly))
            return fail(tr("cannot read the key file %1: %2").arg(p.value("from-file"), f.errorString()));
        key = f.read(16 * 1024);
    }
    key = key.trimmed();
    if (key.isEmpty()) return fail(tr("the key is empty; nothing was kept."));
    if (key.contains('\n') || key.contains('\r'))
        return fail(tr("the key has more than one line; give the key alone."));
    if (const auto why = core::writeSecretFile(file, key.toStdString()))
        return fail(tr("cannot keep the key in %1: %2").arg(app::apiKeysDir(), QString::fromLocal8Bit(why->c_str())));
    std::printf("%s\n", qPrintable(tr("The key of %1 is kept in %2 (readable by you only).")
                                       .arg(QString::fromStdString(name), app::apiKeysDir())));
    return 0;
}

}  // namespace

int runServers(const QStringList& args) {
    const QString what = args.isEmpty() ? QString() : args[0];
    const QStringList rest = args.mid(1);
    if (what == QLatin1String("list")) return runList(rest);
    if (what == QLatin1String("key")) return runKey(rest);
    if (what == QLatin1String("-h") || what == QLatin1String("--help")) {
        std::printf("%s\n",
                    qPrintable(tr("Usage: sitewalk-cli servers list|key [options]\n"
                                  "  list [--servers FILE] [--json]         the model servers and their stages\n"
                                  "  key NAME --from-file FILE|--stdin      keep a server's API key\n"
                                  "  key NAME --clear                       forget it\n"
                                  "The servers file is described in the README (\"Several model servers\").")));
        return 0;
    }
    return usage(tr("sitewalk-cli servers: say list or key. See 'sitewalk-cli servers --help'."));
}

}  // namespace sitewalk::cli
