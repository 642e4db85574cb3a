#pragma once
// The status bar's permanent indicators: robot link, battery, localization, Ollama, and the
// analysis queue / import / export progress. GUI thread only.
#include <QUrl>
#include <QWidget>

#include "runtime/webhook_config.hpp"

class QLabel;
class QProgressBar;
class QStatusBar;

namespace sitewalk::gui {

class StatusIndicators : public QObject {
    Q_OBJECT
public:
    explicit StatusIndicators(QStatusBar* bar);

    void setLink(const QString& text, bool ok);
    void setBattery(double percent);      // < 0: unknown
    void setLocalization(const QString& state);
    void setOllama(const QString& text, bool ok);
    // The endpoint in use: plain HTTP to another machine is marked "unencrypted", with the
    // whole warning in the tooltip.
    void setOllamaEndpoint(const QUrl& endpoint);
    void setQueue(int done, int total);   // total 0 hides the bar
    // Several model servers: each one's state and load (AiWorker::serversChanged); empty hides.
    void setServers(const QString& text, bool all_up);
    QString serversText() const { return servers_text_; }
    // Words on the analysis bar instead of its count while the analysis prepares (e.g. hybrid
    // retrieval embedding the regulations), the long form in its tooltip; empty: the count again.
    // Words on the analysis bar instead of the count (e.g. while the regulations are embedded);
    // with `total` > 0 the bar fills to done/total and the words may use %v and %m. Empty: the count.
    void setQueueNote(const QString& note, const QString& details = {}, int done = 0, int total = 0);
    QString queueNote() const { return queue_note_; }
    void setJob(const QString& what, int percent);  // percent < 0 hides (import, export)
    // The open inspection's webhook: shown while one is set (what was sent, what waits, the
    // last problem in the tooltip); hidden otherwise.
    void setWebhook(const runtime::WebhookStatus& status);
    QString webhookText() const;

    QString linkText() const;
    QString ollamaText() const;
    QString localizationText() const { return localization_text_; }
    QProgressBar* queueBar() const { return queue_; }
    QProgressBar* jobBar() const { return job_; }
    void retranslate();

private:
    void showLink();
    void showBattery();
    void showLocalization();
    void showOllama();
    void showJob();
    void showWebhook();
    QLabel *link_, *battery_, *localization_, *ollama_, *webhook_, *servers_;
    QString servers_text_;
    runtime::WebhookStatus webhook_status_;
    QProgressBar *queue_, *job_;
    void showQueue();
    QUrl ollama_endpoint_;
    QString link_text_, localization_text_, ollama_text_, job_text_, queue_note_, queue_details_;
    int note_done_ = 0, note_total_ = 0;
    int queue_done_ = 0, queue_total_ = 0;
    bool link_ok_ = false, ollama_ok_ = false;
    double battery_percent_ = -1;
};

}  // namespace sitewalk::gui
