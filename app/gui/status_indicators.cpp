#include "app/gui/status_indicators.hpp"

#include <QLabel>
#include <QProgressBar>
#include <QStatusBar>
#include <algorithm>

#include "app/gui/settings_dialog.hpp"

namespace sitewalk::gui {
namespace {
// A coloured dot (rich text) so the state reads at a glance, with the word beside it.
constexpr int kLinkChars = 48;  // about this many characters of the robot's name and health

QString dot(bool ok) {
    return ok ? QStringLiteral("<span style='color:#1a8f3a'>&#9679;</span> ")
              : QStringLiteral("<span style='color:#c40000'>&#9679;</span> ");
}
}  // namespace

StatusIndicators::StatusIndicators(QStatusBar* bar) : QObject(bar) {
    link_ = new QLabel(bar);
    battery_ = new QLabel(bar);
    localization_ = new QLabel(bar);
    ollama_ = new QLabel(bar);
    webhook_ = new QLabel(bar);
    servers_ = new QLabel(bar);
    servers_->setTextFormat(Qt::RichText);
    servers_->setObjectName("statusServers");
    servers_->hide();
    webhook_->setTextFormat(Qt::RichText);
    webhook_->setObjectName("statusWebhook");
    webhook_->hide();
    queue_ = new QProgressBar(bar);
    job_ = new QProgressBar(bar);
    for (auto* p : {queue_, job_}) {
        // Wide enough for "Análisis 376/376" on one line whatever the robot's name
        p->setMinimumWidth(p->fontMetrics().horizontalAdvance(QStringLiteral("Análisis 0000/0000")) + 24);
        p->setMaximumWidth(220);
        p->setTextVisible(true);
        p->hide();
    }
    link_->setTextFormat(Qt::RichText);
    ollama_->setTextFormat(Qt::RichText);
    link_->setObjectName("statusLink");
    ollama_->setObjectName("statusOllama");
    queue_->setObjectName("statusQueue");
    for (QWidget* w : std::initializer_list<QWidget*>{link_, battery_, localization_, ollama_, servers_, webhook_, queue_, job_})
        bar->addPermanentWidget(w);
    retranslate();
}

void StatusIndicators::retranslate() {
    showLink();
    showBattery();
    showLocalization();
    showOllama();
    showWebhook();
    showQueue();
    showJob();
}

void StatusIndicators::setWebhook(const runtime::WebhookStatus& status) {
    webhook_status_ = status;
    showWebhook();
}

QString StatusIndicators::webhookText() const { return webhook_status_.set ? webhook_->toolTip() : QString(); }

void StatusIndicators::showWebhook() {
    const auto& s = webhook_status_;
    webhook_->setVisible(s.set);
    if (!s.set) return;
    // Plain words in the tooltip; on the bar the counts, green while nothing is wrong.
    const bool ok = s.problem.isEmpty() && s.counts.failed == 0 && (s.counts.pending == 0 || s.counts.last_error.empty());
    const QString full = runtime::webhookStatusLine(s);
    webhook_->setText(dot(ok) + tr("Webhook: %1 sent, %2 waiting").arg(s.counts.delivered).arg(s.counts.pending).toHtmlEscaped());
    webhook_->setToolTip(full);
}

// Each setter redraws its own indicator, and only when it changed: the robot's state arrives
// 50 times a second on the GUI thread.
void StatusIndicators::showLink() {
    // A long robot name (a simulated scene's full title) is shortened with "…" so the
    // indicators after it stay in view; the whole of it is in the tooltip.
    const QString link = tr("Robot: %1").arg(link_text_.isEmpty() ? tr("none") : link_text_);
    const QString shown =
        link_->fontMetrics().elidedText(link, Qt::ElideMiddle, link_->fontMetrics().averageCharWidth() * kLinkChars);
    link_->setText(dot(link_ok_) + shown.toHtmlEscaped());
    link_->setToolTip(shown == link ? QString() : link);
}

void StatusIndicators::showBattery() {
    battery_->setText(battery_percent_ < 0 ? tr("Battery: –") : tr("Battery: %1 %").arg(battery_percent_, 0, 'f', 0));
}

void StatusIndicators::showLocalization() {
    localization_->setText(tr("Localization: %1").arg(localization_text_.isEmpty() ? tr("–") : localization_text_));
}

void StatusIndicators::showOllama() {
    QString text = tr("Ollama: %1").arg(ollama_text_.isEmpty() ? tr("not checked") : ollama_text_);
    const QString warning = SettingsDialog::plainHttpWarning(ollama_endpoint_);
    if (!warning.isEmpty()) text += QStringLiteral(" · ") + tr("unencrypted");
    ollama_->setText(dot(ollama_ok_ && warning.isEmpty()) + text.toHtmlEscaped());
    ollama_->setToolTip(warning);
}

void StatusIndicators::showJob() { job_->setFormat(job_text_ + QStringLiteral(" %p%")); }

void StatusIndicators::setLink(const QString& text, bool ok) {
    if (text == link_text_ && ok == link_ok_) return;
    link_text_ = text;
    link_ok_ = ok;
    showLink();
}

void StatusIndicators::setBattery(double percent) {
    if (percent == battery_percent_) return;
    battery_percent_ = percent;
    showBattery();
}

void StatusIndicators::setLocalization(const QString& state) {
    if (state == localization_text_) return;
    localization_text_ = state;
    showLocalization();
}

void StatusIndicators::setOllama(const QString& text, bool ok) {
    if (text == ollama_text_ && ok == ollama_ok_) return;
    ollama_text_ = text;
    ollama_ok_ = ok;
    showOllama();
}

void StatusIndicators::setServers(const QString& text, bool all_up) {
    servers_text_ = text;
    servers_->setText(dot(all_up) + text.toHtmlEscaped());
    servers_->setVisible(!text.isEmpty());
}

void StatusIndicators::setOllamaEndpoint(const QUrl& endpoint) {
    if (endpoint == ollama_endpoint_) return;
    ollama_endpoint_ = endpoint;
    showOllama();
}

void StatusIndicators::setQueue(int done, int total) {
    queue_done_ = done;
    queue_total_ = total;
    showQueue();
}

void StatusIndicators::setQueueNote(const QString& note, const QString& details, int done, int total) {
    queue_note_ = note;
    queue_details_ = details;
    note_done_ = done;
    note_total_ = total;
    showQueue();
}

void StatusIndicators::showQueue() {
    const bool note = !queue_note_.isEmpty();
    queue_->setVisible(note || queue_total_ > 0);
    queue_->setRange(0, std::max(1, note ? note_total_ : queue_total_));
    queue_->setValue(note ? note_done_ : queue_done_);
    queue_->setFormat(note ? queue_note_ : tr("Analysis %v/%m"));
    queue_->setToolTip(note ? queue_details_ : QString());
}

void StatusIndicators::setJob(const QString& what, int percent) {
    job_text_ = what;
    job_->setVisible(percent >= 0);
    job_->setRange(0, 100);
    job_->setValue(std::max(0, percent));
    showJob();
}

QString StatusIndicators::linkText() const { return link_text_; }
QString StatusIndicators::ollamaText() const { return ollama_text_; }

}  // namespace sitewalk::gui
