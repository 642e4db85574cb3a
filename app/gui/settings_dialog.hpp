#pragma once
// Settings: Ollama endpoint (warned about when it is plain HTTP to another machine), a model per stage (from the installed models), analysis frame
// rate, severity threshold per hazard category, retrieval mode and the embedding model of
// hybrid retrieval (from the installed models too), language, theme and large
// controls. Edits a copy; the caller applies it on accept. GUI thread only.
#include <QDialog>
#include <QMap>
#include <QUrl>

#include "app/gui/app_settings.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace sitewalk::gui {

class SettingsDialog : public QDialog {
    Q_OBJECT
public:
    SettingsDialog(const AppSettings& settings, const QStringList& installed_models,
                   QWidget* parent = nullptr);

    AppSettings settings() const;
    void setInstalledModels(const QStringList& models);
    // The warning for an endpoint that sends frames over the network unencrypted (plain
    // HTTP to another machine), in the interface language; empty when there is none.
    static QString plainHttpWarning(const QUrl& endpoint);

signals:
    void refreshModelsRequested(const QString& endpoint);

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    void showEndpointWarning();

    AppSettings base_;
    QLineEdit* endpoint_;
    QComboBox *b1_, *b2_, *b3_, *b4_, *retrieval_, *embedding_, *language_, *theme_;
    QDoubleSpinBox* rate_;
    QSpinBox* load_wait_;
    QSpinBox* token_wait_;
    std::map<core::HazardCategory, QSpinBox*> thresholds_;
    QCheckBox* large_;
    QFormLayout* form_;
    QPushButton* refresh_;
    QLabel* models_note_;
    QLabel* endpoint_warning_;
};

}  // namespace sitewalk::gui
