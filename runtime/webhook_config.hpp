#pragma once
// An inspection's webhook as both programs set it: the URL (in the inspection's store, so it
// can be changed at any time) and the secret that signs the events. The secret never goes into
// the inspection folder, which is handed to others and exported: it is a file of this user's,
// <secrets dir>/<inspection uuid>.secret (mode 0600; the programs pass
// app::webhookSecretsDir()). A copy of the folder elsewhere keeps its events pending until the
// webhook is set there again. Any thread; the store functions open their own store.
#include <QByteArray>
#include <QCoreApplication>
#include <QString>
#include <QUrl>
#include <filesystem>
#include <optional>
#include <string>

#include "core/store/records.hpp"

namespace sitewalk::core {
class InspectionStore;
}

namespace sitewalk::runtime {

// The words of the webhook's messages, in one translation context (console and CLI).
struct WebhookText {
    Q_DECLARE_TR_FUNCTIONS(sitewalk::runtime::Webhook)
};

// A secret shorter than this is refused: it must not be guessable.
inline constexpr int kMinWebhookSecretBytes = 16;

// Why `url` cannot be a webhook; nullopt when it can. Only https://, or http:// to this machine
// (127.0.0.1, ::1, localhost: the rule of the Ollama endpoint, ai/ollama/ollama_config.hpp),
// unless `allow_plain_http`; never a user name or password in it.
std::optional<QString> webhookUrlProblem(const QUrl& url, bool allow_plain_http);
// Why `secret` cannot sign events (empty, too short); nullopt when it can.
std::optional<QString> webhookSecretProblem(const QByteArray& secret);
// A secret as read from a file: without the line ending an editor adds.
QByteArray secretFromFileContents(QByteArray contents);

std::filesystem::path webhookSecretFile(const std::filesystem::path& secrets_dir, const std::string& inspection_uuid);
// The inspection's secret on this machine; nullopt when there is none.
std::optional<QByteArray> readWebhookSecret(const std::filesystem::path& secrets_dir, const std::string& inspection_uuid);

// "sha256=<hex>": HMAC-SHA256 with `secret` over "<timestamp>.<body>" (timestamp in Unix
// seconds, as sent in X-SiteWalk-Timestamp). What a receiver computes to check an event.
QByteArray webhookSignature(const QByteArray& secret, qint64 timestamp, const QByteArray& body);

// Sets the webhook of the inspection in `dir`: checks the URL and the secret, writes the
// secret (atomically, 0600), then the URL into the store. `send_held`: the events recorded
// while no webhook was set are sent too. Returns the problem in words, nullopt when done.
std::optional<QString> setInspectionWebhook(const std::filesystem::path& dir, const QUrl& url, const QByteArray& secret,
                                            const std::filesystem::path& secrets_dir, bool allow_plain_http,
                                            bool send_held);
// Removes the URL and the secret; pending events are held (kept, not sent).
std::optional<QString> clearInspectionWebhook(const std::filesystem::path& dir, const std::filesystem::path& secrets_dir);

// Where an inspection's webhook stands, for `webhook status` and the console's status line.
struct WebhookStatus {
    bool set = false;          // a URL is set
    QString url;
    bool has_secret = false;   // this machine holds the secret
    core::WebhookCounts counts;
    QString problem;           // why events are not being sent now ("" when they are, or none wait)
};
// Reads it from `store`; throws core::StoreError.
WebhookStatus webhookStatusOf(const core::InspectionStore& store, const std::filesystem::path& secrets_dir);
// Reads it from the store (read-only); throws core::StoreError when the folder can't be read.
WebhookStatus inspectionWebhookStatus(const std::filesystem::path& dir, const std::filesystem::path& secrets_dir);
// The status in a line of plain words, e.g. "Webhook: 3 sent, 1 waiting (next try in 40 s): ...".
QString webhookStatusLine(const WebhookStatus& status);

}  // namespace sitewalk::runtime
