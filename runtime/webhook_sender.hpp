#pragma once
// Sends an inspection's webhook events from its store's outbox (core/store: an event is
// written in the transaction of what it announces). One event at a time, oldest due first:
// POST of the stored body with
//   X-SiteWalk-Event: report.ready | finding.status_changed
//   X-SiteWalk-Delivery: the event's id (the same on every attempt: receivers de-duplicate by it)
//   X-SiteWalk-Timestamp: Unix seconds of this attempt
//   X-SiteWalk-Signature: sha256=<hex HMAC-SHA256(secret, "<timestamp>.<body>")>
// A 2xx answer delivers it. No answer (refused, timed out, cut), 408, 429 or 5xx: tried again
// after a back-off that doubles from first_retry up to longest_retry, with jitter; the attempt
// count, the next attempt and the reason are in the store, so a restart (or a killed process)
// carries on where it stopped. Any other answer (a redirect, which is never followed, or a 4xx)
// fails the event for good with its reason. An attempt is bounded in time and in what is read.
// Delivery is at least once: an event whose answer was lost is sent again with its id.
//
// Threads: a QObject for one thread (the console moves it to a thread of its own, WebhookDelivery;
// the CLI runs it in its event loop). It opens its own store there and never blocks on the
// network; whoever writes events is never held up by it beyond SQLite's short writes.
#include <QMetaType>
#include <QObject>
#include <QTimer>
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>

#include "runtime/webhook_config.hpp"

class QNetworkAccessManager;
class QNetworkReply;
class QThread;

namespace sitewalk::core {
class InspectionStore;
}

namespace sitewalk::runtime {

struct WebhookOptions {
    std::chrono::milliseconds request_timeout{10'000};  // a whole attempt: connect, send, answer
    std::chrono::milliseconds first_retry{5'000};        // the back-off after the first failure
    std::chrono::milliseconds longest_retry{3'600'000};  // it doubles up to this
    std::chrono::milliseconds poll{2'000};               // how often the outbox is looked at
    qint64 max_answer_bytes = 4096;                      // of an answer, at most this is read
};

// The back-off before attempt `attempt` + 1 after `attempt` failures (1, 2, ...): the doubled
// delay, capped, of which a random 0-50 % is taken off (so senders that failed together spread).
std::chrono::milliseconds webhookBackoff(const WebhookOptions& options, int attempt);

class WebhookSender : public QObject {
    Q_OBJECT
public:
    WebhookSender(std::filesystem::path inspection_dir, std::filesystem::path secrets_dir, WebhookOptions options = {},
                  QObject* parent = nullptr);
    ~WebhookSender() override;

    WebhookStatus status() const { return status_; }
    bool sending() const { return reply_ != nullptr; }

public slots:
    void start();  // opens the store and begins sending; idempotent
    // Stops: an attempt under way is cut and counts as failed (tried again later).
    void stop();
    void wake();   // look at the outbox now (an event was just written)
    // Pending events waiting for a retry are due now (the user asked to send).
    void sendNow();

signals:
    void statusChanged(const sitewalk::runtime::WebhookStatus& status);
    // Nothing is due now: every event is delivered, failed, held, or waits for its next attempt.
    void idle();

private:
    void step();
    void send(const core::WebhookEventRecord& event, const QUrl& url, const QByteArray& secret);
    void onAnswerStarted();
    void onAnswerData();
    void finishAttempt(const QString& cut_reason = {});
    void publish();
    void scheduleNext();
    bool ensureStore();

    std::filesystem::path dir_, secrets_dir_;
    WebhookOptions options_;
    std::unique_ptr<core::InspectionStore> store_;
    QNetworkAccessManager* network_ = nullptr;
    QNetworkReply* reply_ = nullptr;  // the attempt under way
    core::WebhookEventRecord event_;   // the one being sent
    QByteArray answer_;
    std::optional<int> answer_status_;
    bool decided_ = false;
    QTimer deadline_, poll_;
    WebhookStatus status_;
    bool running_ = false;
};

// The console's delivery: a WebhookSender on a thread of its own while an inspection is open.
// GUI thread (the sender's status comes back queued).
class WebhookDelivery : public QObject {
    Q_OBJECT
public:
    explicit WebhookDelivery(std::filesystem::path secrets_dir, WebhookOptions options = {}, QObject* parent = nullptr);
    ~WebhookDelivery() override;
    void open(const std::filesystem::path& inspection_dir);  // stops the one before
    void close();                                             // joins the thread
    void wake();
    void sendNow();
    WebhookStatus status() const { return status_; }
    const std::filesystem::path& secretsDir() const { return secrets_dir_; }

signals:
    void statusChanged(const sitewalk::runtime::WebhookStatus& status);

private:
    std::filesystem::path secrets_dir_;
    WebhookOptions options_;
    QThread* thread_ = nullptr;
    WebhookSender* sender_ = nullptr;
    WebhookStatus status_;
};

// What `sitewalk-cli webhook send` does: sends what is pending now (retry back-offs skipped
// once), trying again while `max_time` lasts. Runs an event loop on the calling thread.
struct WebhookSendResult {
    WebhookStatus status;      // after the run
    int delivered = 0;         // in this run
    int failed = 0;            // refused for good in this run
};
WebhookSendResult sendPendingWebhookEvents(const std::filesystem::path& inspection_dir,
                                           const std::filesystem::path& secrets_dir, std::chrono::milliseconds max_time,
                                           WebhookOptions options = {});

}  // namespace sitewalk::runtime

Q_DECLARE_METATYPE(sitewalk::runtime::WebhookStatus)
