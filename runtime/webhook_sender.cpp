#include "runtime/webhook_sender.hpp"

#include <QDateTime>
#include <QEventLoop>
#include <QNetworkAccessManager>
#include <QNetworkReply>
#include <QNetworkRequest>
#include <QThread>
#include <algorithm>
#include <cmath>
#include <random>

#include "core/store/inspection_store.hpp"
#include "runtime/worker_threads.hpp"

namespace sitewalk::runtime {

namespace fs = std::filesystem;
using std::chrono::milliseconds;

milliseconds webhookBackoff(const WebhookOptions& o, int attempt) {
    const int doublings = std::clamp(attempt - 1, 0, 40);
    const double full = std::min(static_cast<double>(o.first_retry.count()) * std::pow(2.0, doublings),
                                 static_cast<double>(o.longest_retry.count()));
    thread_local std::mt19937_64 gen{std::random_device{}()};
    const double keep = std::uniform_real_distribution<double>(0.5, 1.0)(gen);
    return milliseconds(static_cast<std::int64_t>(full * keep));
}

namespace {

core::Timestamp after(core::Timestamp t, milliseconds d) {
    return {t.ns + d.count() * 1'000'000};
}

// The first line of an answer, short and printable, for the reason kept in the store.
QString answerSnippet(const QByteArray& body) {
    QString text = QString::fromUtf8(body.left(400)).section(QLatin1Char('\n'), 0, 0).trimmed();
    for (QChar& c : text)
        if (!c.isPrint()) c = QLatin1Char(' ');
    if (text.size() > 200) text = text.left(200) + QStringLiteral("…");
    return text;
}

}  // namespace

WebhookSender::WebhookSender(fs::path inspection_dir, fs::path secrets_dir, WebhookOptions options, QObject* parent)
    : QObject(parent),
      dir_(std::move(inspection_dir)),
      secrets_dir_(std::move(secrets_dir)),
      options_(options),
      deadline_(this),  // children: they move to the sender's thread with it
      poll_(this) {
    qRegisterMetaType<sitewalk::runtime::WebhookStatus>();
    deadline_.setSingleShot(true);
    poll_.setSingleShot(true);
    connect(&deadline_, &QTimer::timeout, this, [this] {
        finishAttempt(WebhookText::tr("no answer within %1 s").arg(options_.request_timeout.count() / 1000.0));
    });
    connect(&poll_, &QTimer::timeout, this, &WebhookSender::step);
}

WebhookSender::~WebhookSender() {
    stop();
}

bool WebhookSender::ensureStore() {
    if (store_) return true;
    try {
        store_ = core::InspectionStore::open(dir_);
        return true;
    } catch (const core::StoreError& e) {
        status_.problem = WebhookText::tr("Webhook events cannot be sent: %1").arg(QString::fromUtf8(e.what()));
        return false;
    }
}

void WebhookSender::start() {
    if (running_) return;
    running_ = true;
    if (!network_) network_ = new QNetworkAccessManager(this);
    ensureStore();
    QTimer::singleShot(0, this, &WebhookSender::step);
}

void WebhookSender::stop() {
    running_ = false;
    poll_.stop();
    if (reply_) finishAttempt(WebhookText::tr("SiteWalk stopped before the webhook answered"));
}

void WebhookSender::wake() {
    if (running_ && !reply_) QTimer::singleShot(0, this, &WebhookSender::step);
}

void WebhookSender::sendNow() {
    if (!ensureStore()) return;
    try {
        store_->webhookEventsDueNow(core::wallNow());
    } catch (const core::StoreError&) {
        // The next step says what is wrong with the store.
    }
    wake();
}

void WebhookSender::publish() {
    if (store_) {
        try {
            status_ = webhookStatusOf(*store_, secrets_dir_);
        } catch (const core::StoreError& e) {
            status_.problem = WebhookText::tr("Webhook events cannot be sent: %1").arg(QString::fromUtf8(e.what()));
        }
    }
    emit statusChanged(status_);
}

void WebhookSender::scheduleNext() {
    if (!running_) return;
    milliseconds wait = options_.poll;
    if (status_.problem.isEmpty() && status_.counts.pending > 0 && status_.counts.next_attempt) {
        const auto until = milliseconds((status_.counts.next_attempt->ns - core::wallNow().ns) / 1'000'000 + 1);
        wait = std::clamp(until, milliseconds(1), options_.poll);
    }
    poll_.start(wait);
}

void WebhookSender::step() {
    if (!running_ || reply_) return;
    poll_.stop();
    if (!ensureStore()) {
        emit statusChanged(status_);
        scheduleNext();
        emit idle();
        return;
    }
    std::optional<core::WebhookEventRecord> event;
    QByteArray secret;
    QUrl url;
    try {
        status_ = webhookStatusOf(*store_, secrets_dir_);
        if (status_.set && status_.problem.isEmpty()) {
            url = QUrl(QString::fromStdString(store_->webhook()->url));
            secret = readWebhookSecret(secrets_dir_, store_->info().uuid).value_or(QByteArray());
            const core::Timestamp now = core::wallNow();
            event = store_->nextDueWebhookEvent(now);
            if (event) {
                // Held until the attempt must have ended; if it never reports (a killed
                // process), it is tried again after its back-off.
                const core::Timestamp lease = after(now, options_.request_timeout + milliseconds(2000));
                if (!store_->claimWebhookEvent(*event, lease,
                                               after(lease, webhookBackoff(options_, event->attempts + 1)))) {
                    QTimer::singleShot(0, this, &WebhookSender::step);  // another sender took it
                    return;
                }
                event->attempts += 1;
            }
        }
    } catch (const core::StoreError& e) {
        status_.problem = WebhookText::tr("Webhook events cannot be sent: %1").arg(QString::fromUtf8(e.what()));
        store_.reset();
        event.reset();
    }
    if (!event) {
        emit statusChanged(status_);
        scheduleNext();
        emit idle();
        return;
    }
    send(*event, url, secret);
}

void WebhookSender::send(const core::WebhookEventRecord& event, const QUrl& url, const QByteArray& secret) {
    event_ = event;
    answer_.clear();
    answer_status_.reset();
    decided_ = false;
    const QByteArray body = QByteArray::fromStdString(event.body);
    const qint64 timestamp = QDateTime::currentSecsSinceEpoch();
    QNetworkRequest request(url);
    request.setHeader(QNetworkRequest::ContentTypeHeader, QByteArrayLiteral("application/json"));
    request.setHeader(QNetworkRequest::UserAgentHeader, QByteArrayLiteral("SiteWalk-Webhook/1"));
    request.setRawHeader("X-SiteWalk-Event", core::toString(event.type));
    request.setRawHeader("X-SiteWalk-Delivery", QByteArray::fromStdString(event.event_id));
    request.setRawHeader("X-SiteWalk-Timestamp", QByteArray::number(timestamp));
    request.setRawHeader("X-SiteWalk-Signature", webhookSignature(secret, timestamp, body));
    // A redirect is an answer, never followed: the events go to the address set and nowhere else.
    request.setAttribute(QNetworkRequest::RedirectPolicyAttribute, QNetworkRequest::ManualRedirectPolicy);
    request.setAttribute(QNetworkRequest::CacheLoadControlAttribute, QNetworkRequest::AlwaysNetwork);
    request.setAttribute(QNetworkRequest::CacheSaveControlAttribute, false);
    request.setAttribute(QNetworkRequest::CookieSaveControlAttribute, QNetworkRequest::Manual);
    reply_ = network_->post(request, body);
    reply_->setReadBufferSize(options_.max_answer_bytes);
    connect(reply_, &QNetworkReply::metaDataChanged, this, &WebhookSender::onAnswerStarted);
    connect(reply_, &QNetworkReply::readyRead, this, &WebhookSender::onAnswerData);
    connect(reply_, &QNetworkReply::finished, this, [this] { finishAttempt(); });
    deadline_.start(options_.request_timeout);
    emit statusChanged(status_);
}

void WebhookSender::onAnswerStarted() {
    if (!reply_) return;
    const QVariant code = reply_->attribute(QNetworkRequest::HttpStatusCodeAttribute);
    if (!code.isValid()) return;
    answer_status_ = code.toInt();
    // A 2xx says it all: the rest of the answer (however slow or long) is not waited for.
    if (*answer_status_ >= 200 && *answer_status_ < 300) finishAttempt();
}

void WebhookSender::onAnswerData() {
    if (!reply_) return;
    answer_ += reply_->read(std::max<qint64>(0, options_.max_answer_bytes - answer_.size()));
    if (answer_.size() >= options_.max_answer_bytes) finishAttempt();  // enough for a reason
}

void WebhookSender::finishAttempt(const QString& cut_reason) {
    if (decided_ || !reply_) return;
    decided_ = true;
    deadline_.stop();
    QNetworkReply* reply = reply_;
    reply_ = nullptr;
    reply->disconnect(this);
    if (!answer_status_) {
        const QVariant code = reply->attribute(QNetworkRequest::HttpStatusCodeAttribute);
        if (code.isValid()) answer_status_ = code.toInt();
    }
    if (reply->isOpen() && answer_.size() < options_.max_answer_bytes)
        answer_ += reply->read(options_.max_answer_bytes - answer_.size());
    const QString network_error = reply->errorString();
    const bool network_failed = reply->error() != QNetworkReply::NoError;
    const QString location = QString::fromUtf8(reply->rawHeader("Location")).left(200);
    bool retry_after_ok = false;
    const qint64 retry_after_s = reply->rawHeader("Retry-After").trimmed().toLongLong(&retry_after_ok);
    const QString phrase = reply->attribute(QNetworkRequest::HttpReasonPhraseAttribute).toString().left(80);
    if (reply->isRunning()) reply->abort();
    reply->deleteLater();

    const core::Timestamp now = core::wallNow();
    milliseconds backoff = webhookBackoff(options_, event_.attempts);
    const std::optional<int> status = answer_status_;
    const QString snippet = answerSnippet(answer_);
    const QString answered = status ? QStringLiteral("HTTP %1%2%3")
                                          .arg(*status)
                                          .arg(phrase.isEmpty() ? QString() : QStringLiteral(" ") + phrase)
                                          .arg(snippet.isEmpty() ? QString() : QStringLiteral(": ") + snippet)
                                    : QString();
    try {
        if (status && *status >= 200 && *status < 300) {
            store_->webhookDelivered(event_.id, *status, now);
            store_->webhookEventsDueNow(now);  // the receiver is back: what waits for a retry goes now
        } else if (status && *status >= 300 && *status < 400) {
            store_->webhookFailed(
                event_.id,
                WebhookText::tr("the webhook answered with a redirect (HTTP %1 to %2), which SiteWalk does "
                                "not follow: set the webhook to the address the events should go to")
                    .arg(*status)
                    .arg(location.isEmpty() ? WebhookText::tr("nowhere") : location)
                    .toStdString(),
                status);
        } else if (status && *status >= 400 && *status < 500 && *status != 408 && *status != 429) {
            store_->webhookFailed(
                event_.id, WebhookText::tr("the webhook refused the event: %1").arg(answered).toStdString(), status);
        } else {
            QString why;
            if (status) {
                why = WebhookText::tr("the webhook answered %1; trying again later").arg(answered);
                if ((*status == 429 || *status == 503) && retry_after_ok && retry_after_s > 0)
                    backoff = std::max(backoff, std::min(milliseconds(retry_after_s * 1000), options_.longest_retry));
            } else if (!cut_reason.isEmpty()) {
                why = WebhookText::tr("%1; trying again later").arg(cut_reason);
            } else {
                why = WebhookText::tr("the webhook could not be reached (%1); trying again later")
                          .arg(network_failed ? network_error : WebhookText::tr("no answer"));
            }
            store_->webhookRetryLater(event_.id, why.toStdString(), status, after(now, backoff));
        }
    } catch (const core::StoreError& e) {
        // The attempt stays counted; its lease runs out and the event is tried again.
        status_.problem = WebhookText::tr("Webhook events cannot be sent: %1").arg(QString::fromUtf8(e.what()));
        store_.reset();
    }
    publish();
    if (running_) QTimer::singleShot(0, this, &WebhookSender::step);
}

// ---- the console's thread ------------------------------------------------------------

WebhookDelivery::WebhookDelivery(fs::path secrets_dir, WebhookOptions options, QObject* parent)
    : QObject(parent), secrets_dir_(std::move(secrets_dir)), options_(options) {
    qRegisterMetaType<sitewalk::runtime::WebhookStatus>();
}

WebhookDelivery::~WebhookDelivery() {
    close();
}

void WebhookDelivery::open(const fs::path& inspection_dir) {
    close();
    thread_ = new QThread(this);
    thread_->setObjectName(QStringLiteral("webhook"));
    sender_ = new WebhookSender(inspection_dir, secrets_dir_, options_);
    sender_->moveToThread(thread_);
    connect(thread_, &QThread::finished, sender_, &QObject::deleteLater);
    connect(
        sender_, &WebhookSender::statusChanged, this,
        [this](const WebhookStatus& s) {
            status_ = s;
            emit statusChanged(s);
        },
        Qt::QueuedConnection);
    startBelowMain(thread_, WorkPriority::Batch);
    QMetaObject::invokeMethod(sender_, &WebhookSender::start, Qt::QueuedConnection);
}

void WebhookDelivery::close() {
    if (!thread_) return;
    // The sender stops (an attempt under way is counted and tried again later) and is deleted
    // on its own thread when the loop ends.
    QMetaObject::invokeMethod(sender_, &WebhookSender::stop, Qt::QueuedConnection);
    thread_->quit();
    thread_->wait();
    delete thread_;
    thread_ = nullptr;
    sender_ = nullptr;
    status_ = {};
    emit statusChanged(status_);
}

void WebhookDelivery::wake() {
    if (sender_) QMetaObject::invokeMethod(sender_, &WebhookSender::wake, Qt::QueuedConnection);
}

void WebhookDelivery::sendNow() {
    if (sender_) QMetaObject::invokeMethod(sender_, &WebhookSender::sendNow, Qt::QueuedConnection);
}

// ---- the CLI's run -------------------------------------------------------------------

WebhookSendResult sendPendingWebhookEvents(const fs::path& inspection_dir, const fs::path& secrets_dir,
                                           milliseconds max_time, WebhookOptions options) {
    WebhookSendResult result;
    WebhookStatus before;
    try {
        before = inspectionWebhookStatus(inspection_dir, secrets_dir);
    } catch (const core::StoreError& e) {
        result.status.problem = QString::fromUtf8(e.what());
        return result;
    }
    {
        WebhookSender sender(inspection_dir, secrets_dir, options);
        QEventLoop loop;
        const core::Timestamp deadline = after(core::wallNow(), max_time);
        QTimer::singleShot(max_time, &loop, &QEventLoop::quit);
        QObject::connect(&sender, &WebhookSender::idle, &loop, [&] {
            const WebhookStatus s = sender.status();
            // Done when nothing waits, when nothing can be sent, or when the next try is too late.
            if (s.counts.pending == 0 || !s.problem.isEmpty() || !s.counts.next_attempt ||
                *s.counts.next_attempt > deadline)
                loop.quit();
        });
        sender.start();
        sender.sendNow();
        loop.exec();
        sender.stop();
    }
    try {
        result.status = inspectionWebhookStatus(inspection_dir, secrets_dir);
    } catch (const core::StoreError& e) {
        result.status.problem = QString::fromUtf8(e.what());
    }
    result.delivered = result.status.counts.delivered - before.counts.delivered;
    result.failed = result.status.counts.failed - before.counts.failed;
    return result;
}

}  // namespace sitewalk::runtime
