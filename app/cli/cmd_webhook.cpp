// sitewalk-cli webhook set|clear|status|send DIR: an inspection's signed webhook (the same
// runtime code the console runs: runtime/webhook_config.hpp, runtime/webhook_sender.hpp).
#include <QCommandLineParser>
#include <QDateTime>
#include <QFile>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/cli/cli_text.hpp"
#include "app/cli/command.hpp"
#include "app/cli/option_values.hpp"
#include "app/common/user_paths.hpp"
#include "core/store/inspection_store.hpp"
#include "runtime/webhook_config.hpp"
#include "runtime/webhook_sender.hpp"

namespace sitewalk::cli {

namespace {

std::filesystem::path secretsDir() {
    return app::webhookSecretsDir().toStdString();
}

int usage(const QString& text) {
    std::fprintf(stderr, "%s\n", qPrintable(text));
    return 2;
}

int fail(const QString& text) {
    std::fprintf(stderr, "sitewalk-cli webhook: %s\n", qPrintable(text));
    return 1;
}

QString when(const std::optional<core::Timestamp>& t) {
    if (!t) return tr("never");
    return QDateTime::fromMSecsSinceEpoch(t->millis()).toString(Qt::ISODate);
}

nlohmann::json statusJson(const runtime::WebhookStatus& s) {
    nlohmann::json j{{"set", s.set},
                     {"url", s.url.toStdString()},
                     {"has_secret", s.has_secret},
                     {"held", s.counts.held},
                     {"pending", s.counts.pending},
                     {"delivered", s.counts.delivered},
                     {"failed", s.counts.failed},
                     {"last_error", s.counts.last_error},
                     {"problem", s.problem.toStdString()}};
    j["last_delivered"] =
        s.counts.last_delivered ? nlohmann::json(when(s.counts.last_delivered).toStdString()) : nullptr;
    j["next_attempt"] = s.counts.next_attempt ? nlohmann::json(when(s.counts.next_attempt).toStdString()) : nullptr;
    return j;
}

void printStatus(const runtime::WebhookStatus& s) {
    if (s.set)
        std::printf(
            "%s\n",
            qPrintable(
                tr("Webhook: %1 (secret on this computer: %2)").arg(s.url, s.has_secret ? tr("yes") : tr("no"))));
    else
        std::printf("%s\n", qPrintable(tr("Webhook: none set")));
    std::printf("%s\n", qPrintable(tr("  events: %1 waiting, %2 delivered, %3 failed, %4 held (recorded while no "
                                      "webhook was set)")
                                       .arg(s.counts.pending)
                                       .arg(s.counts.delivered)
                                       .arg(s.counts.failed)
                                       .arg(s.counts.held)));
    if (s.counts.pending > 0 && s.counts.next_attempt)
        std::printf("%s\n", qPrintable(tr("  next try: %1").arg(when(s.counts.next_attempt))));
    if (s.counts.last_delivered)
        std::printf("%s\n", qPrintable(tr("  last delivered: %1").arg(when(s.counts.last_delivered))));
    if (!s.counts.last_error.empty())
        std::printf("%s\n", qPrintable(tr("  last problem: %1").arg(QString::fromStdString(s.counts.last_error))));
    if (!s.problem.isEmpty()) std::printf("  %s\n", qPrintable(s.problem));
}

int runSet(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(
        tr("Send the inspection's events (report ready, a finding's status changed) to a URL, "
           "signed with a secret."));
    p.addHelpOption();
    p.addPositionalArgument("DIR", tr("The inspection folder."));
    p.addOption({"url", tr("Where the events go: https://..., or http://127.0.0.1:PORT/... on this machine."), "URL"});
    p.addOption({"secret-file",
                 tr("A file holding the secret the receiver checks the signature with (at least 16 "
                    "characters). It is copied to your configuration folder, never into the inspection."),
                 "FILE"});
    p.addOption({"send-held", tr("Also send the events recorded before a webhook was set.")});
    p.addOption({"allow-plain-http", tr("Allow plain http:// to another machine (the events travel unencrypted).")});
    p.process(QStringList{"sitewalk-cli webhook set"} + args);
    if (p.positionalArguments().size() != 1 || !p.isSet("url") || !p.isSet("secret-file"))
        return usage(
            tr("sitewalk-cli webhook set: give the inspection folder, --url and --secret-file. See "
               "--help."));
    QFile file(p.value("secret-file"));
    if (!file.open(QIODevice::ReadOnly))
        return fail(tr("cannot read the secret file %1: %2").arg(p.value("secret-file"), file.errorString()));
    const QByteArray secret = runtime::secretFromFileContents(file.read(64 * 1024));
    const QUrl url(p.value("url"), QUrl::StrictMode);
    const std::filesystem::path dir = p.positionalArguments()[0].toStdString();
    if (const auto problem = runtime::setInspectionWebhook(dir, url, secret, secretsDir(), p.isSet("allow-plain-http"),
                                                           p.isSet("send-held")))
        return fail(*problem);
    std::printf("%s\n", qPrintable(tr("Webhook set: events of this inspection go to %1, signed with the secret "
                                      "(kept in %2).")
                                       .arg(url.toString(QUrl::RemoveUserInfo), app::webhookSecretsDir())));
    std::printf("%s\n", qPrintable(tr("They are sent while the console has the inspection open, or by 'sitewalk-cli "
                                      "webhook send'.")));
    return 0;
}

int runClear(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(tr("Stop sending the inspection's events; the waiting ones are kept, not sent."));
    p.addHelpOption();
    p.addPositionalArgument("DIR", tr("The inspection folder."));
    p.process(QStringList{"sitewalk-cli webhook clear"} + args);
    if (p.positionalArguments().size() != 1)
        return usage(tr("sitewalk-cli webhook clear: give one inspection folder. See --help."));
    if (const auto problem = runtime::clearInspectionWebhook(p.positionalArguments()[0].toStdString(), secretsDir()))
        return fail(*problem);
    std::printf("%s\n", qPrintable(tr("Webhook cleared: events are still recorded, and kept until a webhook is set.")));
    return 0;
}

int runStatus(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(tr("Show the inspection's webhook and how its events stand."));
    p.addHelpOption();
    p.addPositionalArgument("DIR", tr("The inspection folder."));
    p.addOption({"json", tr("Print as JSON.")});
    p.process(QStringList{"sitewalk-cli webhook status"} + args);
    if (p.positionalArguments().size() != 1)
        return usage(tr("sitewalk-cli webhook status: give one inspection folder. See --help."));
    try {
        const auto s = runtime::inspectionWebhookStatus(p.positionalArguments()[0].toStdString(), secretsDir());
        if (p.isSet("json"))
            std::printf("%s\n", jsonOutput(statusJson(s)).c_str());
        else
            printStatus(s);
    } catch (const core::StoreError& e) {
        return fail(QString::fromUtf8(e.what()));
    }
    return 0;
}

int runSend(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(
        tr("Send the inspection's waiting events now, trying again while --max-time lasts. "
           "Exit code 0: nothing is left waiting; 1: events are left (see 'webhook status')."));
    p.addHelpOption();
    p.addPositionalArgument("DIR", tr("The inspection folder."));
    p.addOption({"max-time", tr("Stop after this many seconds (default 30)."), "S", "30"});
    p.addOption({"timeout", tr("Give up one attempt after this many seconds (default 10)."), "S", "10"});
    p.addOption({"retry-failed", tr("Also send again the events the receiver refused before.")});
    p.process(QStringList{"sitewalk-cli webhook send"} + args);
    if (p.positionalArguments().size() != 1)
        return usage(tr("sitewalk-cli webhook send: give one inspection folder. See --help."));
    const auto max_time = numberWithin(p.value("max-time"), 0.1, 86400);
    const auto timeout = numberWithin(p.value("timeout"), 0.1, 600);
    if (!max_time)
        return usage(
            tr("sitewalk-cli webhook send: --max-time must be a number of seconds from 0.1 to "
               "86400."));
    if (!timeout) return usage(tr("sitewalk-cli webhook send: --timeout must be a number of seconds from 0.1 to 600."));
    const std::filesystem::path dir = p.positionalArguments()[0].toStdString();
    if (p.isSet("retry-failed")) {
        try {
            core::InspectionStore::open(dir)->retryFailedWebhookEvents();
        } catch (const core::StoreError& e) {
            return fail(QString::fromUtf8(e.what()));
        }
    }
    runtime::WebhookOptions options;
    options.request_timeout = std::chrono::milliseconds(static_cast<long long>(*timeout * 1000));
    const auto r = runtime::sendPendingWebhookEvents(
        dir, secretsDir(), std::chrono::milliseconds(static_cast<long long>(*max_time * 1000)), options);
    if (!r.status.set && r.status.counts.pending == 0 && r.status.problem.isEmpty() && r.status.counts.held > 0)
        return fail(tr("no webhook is set for this inspection, so its events are kept, not sent "
                       "(%1 of them). Set "
                       "one with 'sitewalk-cli webhook set'.")
                        .arg(r.status.counts.held));
    std::printf("%s\n", qPrintable(tr("Delivered %1, refused %2 in this run.").arg(r.delivered).arg(r.failed)));
    printStatus(r.status);
    return r.status.counts.pending > 0 || r.failed > 0 || !r.status.problem.isEmpty() ? 1 : 0;
}

}  // namespace

int runWebhook(const QStringList& args) {
    const QString what = args.isEmpty() ? QString() : args[0];
    const QStringList rest = args.mid(1);
    if (what == QLatin1String("set")) return runSet(rest);
    if (what == QLatin1String("clear")) return runClear(rest);
    if (what == QLatin1String("status")) return runStatus(rest);
    if (what == QLatin1String("send")) return runSend(rest);
    if (what == QLatin1String("-h") || what == QLatin1String("--help")) {
        std::printf("%s\n",
                    qPrintable(tr("Usage: sitewalk-cli webhook set|clear|status|send DIR [options]\n"
                                  "  set DIR --url URL --secret-file FILE   send the inspection's events to URL\n"
                                  "  clear DIR                              stop sending them\n"
                                  "  status DIR [--json]                    how its events stand\n"
                                  "  send DIR                               send the waiting events now\n"
                                  "Run 'sitewalk-cli webhook <action> --help' for an action's options.")));
        return 0;
    }
    return usage(
        tr("sitewalk-cli webhook: say set, clear, status or send, then the inspection folder. See "
           "'sitewalk-cli webhook --help'."));
}

}  // namespace sitewalk::cli
