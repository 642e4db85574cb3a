#include "app/gui/webhook_dialog.hpp"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QFile>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "core/store/inspection_store.hpp"

namespace sitewalk::gui {

WebhookDialog::WebhookDialog(std::filesystem::path inspection_dir, std::filesystem::path secrets_dir,
                             const runtime::WebhookStatus& status, QWidget* parent)
    : QDialog(parent),
      dir_(std::move(inspection_dir)),
      secrets_dir_(std::move(secrets_dir)),
      had_secret_(status.has_secret) {
    setObjectName("webhookDialog");
    setWindowTitle(tr("Webhook"));
    auto* intro = new QLabel(tr("SiteWalk can tell a site office's system when this inspection's report is ready and "
                                "when a finding's status changes: it sends a JSON event to the address below, signed "
                                "with the secret you share with that system. Events wait while it is unreachable."),
                             this);
    intro->setWordWrap(true);
    url_ = new QLineEdit(status.url, this);
    url_->setObjectName("webhookUrl");
    url_->setPlaceholderText(tr("https://example.com/sitewalk"));
    secret_ = new QLineEdit(this);
    secret_->setObjectName("webhookSecret");
    secret_->setEchoMode(QLineEdit::Password);
    secret_->setPlaceholderText(had_secret_ ? tr("Leave empty to keep the current secret")
                                            : tr("At least %1 characters").arg(runtime::kMinWebhookSecretBytes));
    from_file_ = new QPushButton(tr("From file…"), this);
    connect(from_file_, &QPushButton::clicked, this, &WebhookDialog::readSecretFile);
    auto* secret_row = new QHBoxLayout;
    secret_row->addWidget(secret_, 1);
    secret_row->addWidget(from_file_);
    send_held_ = new QCheckBox(
        tr("Also send the %n event(s) recorded while no webhook was set", nullptr, status.counts.held), this);
    send_held_->setVisible(status.counts.held > 0);
    plain_http_ = new QCheckBox(tr("Allow plain http:// to another machine (events travel unencrypted)"), this);
    status_ = new QLabel(runtime::webhookStatusLine(status), this);
    status_->setWordWrap(true);
    problem_ = new QLabel(this);
    problem_->setObjectName("webhookProblem");
    problem_->setWordWrap(true);
    problem_->setStyleSheet(QStringLiteral("color:#c40000"));
    problem_->hide();

    auto* form = new QFormLayout;
    form->addRow(tr("Address:"), url_);
    form->addRow(tr("Secret:"), secret_row);
    auto* buttons = new QDialogButtonBox(this);
    save_ = buttons->addButton(tr("Save"), QDialogButtonBox::AcceptRole);
    remove_ = buttons->addButton(tr("Remove webhook"), QDialogButtonBox::DestructiveRole);
    remove_->setEnabled(status.set);
    buttons->addButton(QDialogButtonBox::Cancel);
    connect(save_, &QPushButton::clicked, this, [this] {
        if (save()) accept();
    });
    connect(remove_, &QPushButton::clicked, this, [this] {
        if (remove()) accept();
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(intro);
    layout->addLayout(form);
    layout->addWidget(send_held_);
    layout->addWidget(plain_http_);
    layout->addWidget(status_);
    layout->addWidget(problem_);
    layout->addWidget(buttons);
}

void WebhookDialog::readSecretFile() {
    const QString name = QFileDialog::getOpenFileName(this, tr("The file that holds the webhook secret"));
    if (name.isEmpty()) return;
    QFile f(name);
    if (!f.open(QIODevice::ReadOnly)) {
        problem_->setText(tr("Cannot read %1: %2").arg(name, f.errorString()));
        problem_->show();
        return;
    }
    secret_->setText(QString::fromUtf8(runtime::secretFromFileContents(f.read(64 * 1024))));
}

bool WebhookDialog::save() {
    QByteArray secret = secret_->text().toUtf8();
    std::string uuid;
    if (secret.isEmpty() && had_secret_) {
        // The current one stays: read back from the user's folder, never shown.
        try {
            uuid = core::InspectionStore::open(dir_, core::InspectionStore::Mode::ReadOnly)->info().uuid;
        } catch (const core::StoreError& e) {
            problem_->setText(QString::fromUtf8(e.what()));
            problem_->show();
            return false;
        }
        secret = runtime::readWebhookSecret(secrets_dir_, uuid).value_or(QByteArray());
    }
    const auto problem = runtime::setInspectionWebhook(dir_, QUrl(url_->text().trimmed(), QUrl::StrictMode), secret,
                                                       secrets_dir_, plain_http_->isChecked(), send_held_->isChecked());
    secret_->clear();
    if (problem) {
        problem_->setText(*problem);
        problem_->show();
        return false;
    }
    return true;
}

bool WebhookDialog::remove() {
    if (const auto problem = runtime::clearInspectionWebhook(dir_, secrets_dir_)) {
        problem_->setText(*problem);
        problem_->show();
        return false;
    }
    return true;
}

}  // namespace sitewalk::gui
