#include "app/gui/settings_dialog.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>

#include "ai/ollama/ollama_config.hpp"
#include "app/common/program_language.hpp"

namespace sitewalk::gui {
namespace {

// What "the system's language" is here, in its own words: the console falls back to English
// for a language it has no translation for.
QString systemLanguageName() {
    return app::systemLanguageCode() == "es" ? QStringLiteral("Español") : QStringLiteral("English");
}
QComboBox* modelBox(const QString& current, QWidget* parent) {
    auto* b = new QComboBox(parent);
    b->setEditable(true);  // a model not installed yet can still be named
    b->setCurrentText(current);
    return b;
}
}  // namespace

SettingsDialog::SettingsDialog(const AppSettings& settings, const QStringList& installed_models,
                               QWidget* parent)
    : QDialog(parent), base_(settings) {
    endpoint_ = new QLineEdit(settings.ollama_endpoint, this);
    refresh_ = new QPushButton(this);
    b1_ = modelBox(settings.model_b1, this);
    b2_ = modelBox(settings.model_b2, this);
    b3_ = modelBox(settings.model_b3, this);
    b4_ = modelBox(settings.model_b4, this);
    models_note_ = new QLabel(this);
    models_note_->setWordWrap(true);
    endpoint_warning_ = new QLabel(this);
    endpoint_warning_->setObjectName("endpointWarning");
    endpoint_warning_->setWordWrap(true);
    endpoint_warning_->setTextFormat(Qt::PlainText);
    rate_ = new QDoubleSpinBox(this);
    rate_->setRange(kMinFrameRate, kMaxFrameRate);
    rate_->setSingleStep(0.5);
    rate_->setDecimals(1);
    rate_->setValue(settings.frame_rate);
    const auto seconds = [this](int value, const char* name) {
        auto* box = new QSpinBox(this);
        box->setRange(kMinTimeout, kMaxTimeout);
        box->setValue(std::clamp(value, kMinTimeout, kMaxTimeout));
        box->setObjectName(QLatin1String(name));
        return box;
    };
    load_wait_ = seconds(settings.first_load_timeout_s, "firstLoadTimeout");
    token_wait_ = seconds(settings.first_token_timeout_s, "firstTokenTimeout");
    for (const auto c : core::allValues<core::HazardCategory>()) {
        auto* s = new QSpinBox(this);
        s->setRange(1, 5);
        const auto it = settings.severity_threshold.find(c);
        s->setValue(it == settings.severity_threshold.end() ? 4 : it->second);
        s->setObjectName(QStringLiteral("threshold_") + QLatin1String(core::toString(c)));
        thresholds_[c] = s;
    }
    // The items carry the mode itself (as int); the words are set in retranslate().
    retrieval_ = new QComboBox(this);
    retrieval_->setObjectName("retrievalMode");
    retrieval_->addItem(QString(), static_cast<int>(core::RetrievalMode::Bm25));
    retrieval_->addItem(QString(), static_cast<int>(core::RetrievalMode::Hybrid));
    retrieval_->setCurrentIndex(retrieval_->findData(static_cast<int>(settings.retrieval_mode)));
    const auto hybrid = [this] { return retrieval_->currentData().toInt() == static_cast<int>(core::RetrievalMode::Hybrid); };
    embedding_ = modelBox(settings.embedding_model, this);
    embedding_->setObjectName("embeddingModel");
    // Only hybrid retrieval embeds: with keywords alone the model is not asked for.
    embedding_->setEnabled(hybrid());
    connect(retrieval_, &QComboBox::currentIndexChanged, this, [this, hybrid] { embedding_->setEnabled(hybrid()); });
    language_ = new QComboBox(this);
    language_->addItem(tr("The system's (%1)").arg(systemLanguageName()), QString());
    language_->addItem(QStringLiteral("English"), "en");
    language_->addItem(QStringLiteral("Español"), "es");
    language_->setCurrentIndex(std::max(0, language_->findData(settings.language)));
    theme_ = new QComboBox(this);
    theme_->addItem(QString(), "normal");
    theme_->addItem(QString(), "daylight");
    theme_->setCurrentIndex(settings.theme == "daylight" ? 1 : 0);
    large_ = new QCheckBox(this);
    large_->setChecked(settings.large_controls);

    form_ = new QFormLayout;
    auto* ep = new QHBoxLayout;
    ep->addWidget(endpoint_, 1);
    ep->addWidget(refresh_);
    form_->addRow(new QLabel(this), ep);
    form_->addRow(new QLabel(this), endpoint_warning_);
    form_->addRow(new QLabel(this), models_note_);
    for (auto* w : {b1_, b2_, b3_, b4_}) form_->addRow(new QLabel(this), w);
    form_->addRow(new QLabel(this), rate_);
    form_->addRow(new QLabel(this), load_wait_);
    form_->addRow(new QLabel(this), token_wait_);
    for (const auto& [category, box] : thresholds_) form_->addRow(new QLabel(this), box);
    form_->addRow(new QLabel(this), retrieval_);
    form_->addRow(new QLabel(this), embedding_);
    form_->addRow(new QLabel(this), language_);
    form_->addRow(new QLabel(this), theme_);
    form_->addRow(new QLabel(this), large_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(refresh_, &QPushButton::clicked, this, [this] { emit refreshModelsRequested(endpoint_->text()); });
    connect(endpoint_, &QLineEdit::textChanged, this, &SettingsDialog::showEndpointWarning);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form_);
    layout->addWidget(buttons);
    // Every label's mnemonic (Alt+letter) jumps to its field: all of it works from the keyboard.
    for (int row = 0; row < form_->rowCount(); ++row) {
        auto* label_item = form_->itemAt(row, QFormLayout::LabelRole);
        auto* field_item = form_->itemAt(row, QFormLayout::FieldRole);
        auto* label = label_item ? qobject_cast<QLabel*>(label_item->widget()) : nullptr;
        if (!label || !field_item) continue;
        QWidget* field = field_item->widget();
        if (!field && field_item->layout() && field_item->layout()->count() > 0)
            field = field_item->layout()->itemAt(0)->widget();
        if (field) label->setBuddy(field);
    }
    setInstalledModels(installed_models);
    retranslate();
}

void SettingsDialog::retranslate() {
    setWindowTitle(tr("Settings"));
    refresh_->setText(tr("&Check"));
    refresh_->setToolTip(tr("Ask the server which models are installed"));
    const QStringList labels = {tr("Ollama &endpoint:"), QString(), QString(),
                                tr("B1 &caption model:"), tr("B2 &rules model:"),
                                tr("B3 &assessment model:"), tr("B4 re&port model:"),
                                tr("Analysis &frame rate (per s):"), tr("Wait for a mo&del to load:"),
                                tr("Wait for an &answer to start:")};
    for (int row = 0; row < labels.size(); ++row)
        if (auto* item = form_->itemAt(row, QFormLayout::LabelRole))
            if (auto* l = qobject_cast<QLabel*>(item->widget())) l->setText(labels[row]);
    const auto name = [](core::HazardCategory c) {
        switch (c) {
            case core::HazardCategory::Falls: return tr("Falls");
            case core::HazardCategory::Housekeeping: return tr("Housekeeping");
            case core::HazardCategory::Ppe: return tr("PPE");
            case core::HazardCategory::Electrical: return tr("Electrical");
            case core::HazardCategory::StruckBy: return tr("Struck-by");
            case core::HazardCategory::Other: return tr("Other");
        }
        return QString();
    };
    int row = labels.size();
    for (const auto& [category, box] : thresholds_) {
        if (auto* item = form_->itemAt(row, QFormLayout::LabelRole))
            if (auto* l = qobject_cast<QLabel*>(item->widget()))
                l->setText(tr("Unsafe from severity (%1):").arg(name(category)));
        ++row;
    }
    const QStringList tail = {tr("Re&trieval:"), tr("E&mbedding model:"), tr("&Language:"), tr("T&heme:"), QString()};
    for (int i = 0; i < tail.size(); ++i)
        if (auto* item = form_->itemAt(row + i, QFormLayout::LabelRole))
            if (auto* l = qobject_cast<QLabel*>(item->widget())) l->setText(tail[i]);
    retrieval_->setItemText(0, tr("Keywords (BM25)"));
    retrieval_->setItemText(1, tr("Hybrid (keywords + embeddings)"));
    embedding_->setToolTip(tr("The model hybrid retrieval embeds the regulations and each caption with "
                              "(install it with ollama pull)"));
    theme_->setItemText(0, tr("Normal"));
    theme_->setItemText(1, tr("Daylight (high contrast)"));
    large_->setText(tr("&Large touch-friendly controls"));
    for (auto* box : {load_wait_, token_wait_}) box->setSuffix(tr(" s"));
    load_wait_->setToolTip(tr("How long a model's first request may wait for its first words while the server "
                              "loads the model (a large model on a laptop GPU can take minutes)"));
    token_wait_->setToolTip(tr("How long any later request may wait for its first words before it is tried again"));
    for (const auto& [category, t] : thresholds_) t->setToolTip(tr("Frames of this category at or above this severity count as unsafe"));
    showEndpointWarning();
}

QString SettingsDialog::plainHttpWarning(const QUrl& endpoint) {
    if (!ai::ollama::isPlainHttpOffThisMachine(endpoint)) return {};
    return tr("%1 is another machine reached over plain HTTP: camera frames and site descriptions will "
              "leave this machine unencrypted. Use http://127.0.0.1:11434 or an HTTPS endpoint you trust.")
        .arg(ai::ollama::displayEndpoint(endpoint));
}

void SettingsDialog::showEndpointWarning() {
    const QString warning = plainHttpWarning(QUrl(endpoint_->text().trimmed()));
    endpoint_warning_->setText(warning);
    form_->setRowVisible(endpoint_warning_, !warning.isEmpty());
}

void SettingsDialog::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QDialog::changeEvent(event);
}

void SettingsDialog::setInstalledModels(const QStringList& models) {
    for (auto* b : {b1_, b2_, b3_, b4_, embedding_}) {
        const QString current = b->currentText();
        b->clear();
        b->addItems(models);
        b->setCurrentText(current);
    }
    models_note_->setText(models.isEmpty() ? tr("No installed models found: is Ollama running at this address?")
                                           : tr("%n model(s) installed on the server.", nullptr, static_cast<int>(models.size())));
}

AppSettings SettingsDialog::settings() const {
    AppSettings s = base_;
    s.ollama_endpoint = endpoint_->text().trimmed();
    s.model_b1 = b1_->currentText();
    s.model_b2 = b2_->currentText();
    s.model_b3 = b3_->currentText();
    s.model_b4 = b4_->currentText();
    s.frame_rate = rate_->value();
    s.first_load_timeout_s = load_wait_->value();
    s.first_token_timeout_s = token_wait_->value();
    for (const auto& [category, box] : thresholds_) s.severity_threshold[category] = box->value();
    s.retrieval_mode = static_cast<core::RetrievalMode>(retrieval_->currentData().toInt());
    s.embedding_model = embedding_->currentText().trimmed();
    if (s.embedding_model.isEmpty()) s.embedding_model = QString::fromLatin1(ai::stages::kDefaultEmbeddingModel);
    s.language = language_->currentData().toString();
    s.theme = theme_->currentData().toString();
    s.large_controls = large_->isChecked();
    return s;
}

}  // namespace sitewalk::gui
