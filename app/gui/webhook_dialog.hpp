#pragma once
// Edit ▸ Webhook: where the open inspection's events (report ready, a finding's status
// changed) are sent, and the secret that signs them; the same runtime code as
// `sitewalk-cli webhook set/clear` (runtime/webhook_config.hpp). Writes on Save or Remove; the
// secret is kept with the user (never in the inspection) and never shown. GUI thread only.
#include <QDialog>
#include <filesystem>

#include "runtime/webhook_config.hpp"

class QCheckBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace sitewalk::gui {

class WebhookDialog : public QDialog {
    Q_OBJECT
public:
    WebhookDialog(std::filesystem::path inspection_dir, std::filesystem::path secrets_dir,
                  const runtime::WebhookStatus& status, QWidget* parent = nullptr);

    QLineEdit* urlEdit() const { return url_; }
    QLineEdit* secretEdit() const { return secret_; }
    QCheckBox* sendHeldBox() const { return send_held_; }
    QPushButton* saveButton() const { return save_; }
    QPushButton* removeButton() const { return remove_; }
    QLabel* problemLabel() const { return problem_; }
    // Saves as the Save button does; false (with the reason shown) when it could not.
    bool save();
    bool remove();

private:
    void readSecretFile();

    std::filesystem::path dir_, secrets_dir_;
    bool had_secret_ = false;
    QLineEdit *url_, *secret_;
    QCheckBox *send_held_, *plain_http_;
    QLabel *status_, *problem_;
    QPushButton *save_, *remove_, *from_file_;
};

}  // namespace sitewalk::gui
