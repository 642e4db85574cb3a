#include "app/gui/review/finding_editor.hpp"

#include <QComboBox>
#include <QDate>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>

namespace sitewalk::gui {

FindingEditor::FindingEditor(QWidget* parent) : QWidget(parent) {
    auto* form = new QFormLayout(this);
    origin_ = new QLabel(this);
    title_ = new QLineEdit(this);
    status_ = new QComboBox(this);
    // The boxes carry the values (as int); their words are set in retranslate().
    for (const auto s : core::allValues<core::FindingStatus>()) status_->addItem(QString(), static_cast<int>(s));
    severity_ = new QSpinBox(this);
    severity_->setRange(0, 5);
    category_ = new QComboBox(this);
    category_->setEditable(true);
    for (const auto c : core::allValues<core::HazardCategory>()) category_->addItem(QString(), static_cast<int>(c));
    text_ = new QPlainTextEdit(this);
    text_->setMinimumHeight(60);
    clauses_ = new QLineEdit(this);
    frames_ = new QLineEdit(this);
    action_ = new QPlainTextEdit(this);
    action_->setMinimumHeight(40);
    responsible_ = new QLineEdit(this);
    due_ = new QLineEdit(this);
    notes_ = new QPlainTextEdit(this);
    notes_->setMinimumHeight(40);
    apply_ = new QPushButton(this);
    revert_ = new QPushButton(this);

    form->addRow(origin_);
    const auto row = [&](QLabel*& label, QWidget* field) {
        label = new QLabel(this);
        label->setBuddy(field);
        form->addRow(label, field);
    };
    row(title_label_, title_);
    row(status_label_, status_);
    row(severity_label_, severity_);
    row(category_label_, category_);
    row(text_label_, text_);
    row(clauses_label_, clauses_);
    row(frames_label_, frames_);
    row(action_label_, action_);
    row(responsible_label_, responsible_);
    row(due_label_, due_);
    row(notes_label_, notes_);
    auto* buttons = new QHBoxLayout;
    buttons->addStretch();
    buttons->addWidget(revert_);
    buttons->addWidget(apply_);
    form->addRow(buttons);
    retranslate();

    auto touched = [this] { setModified(true); };
    connect(title_, &QLineEdit::textEdited, this, touched);
    connect(status_, &QComboBox::activated, this, touched);
    connect(severity_, &QSpinBox::valueChanged, this, touched);
    connect(category_, &QComboBox::currentTextChanged, this, touched);
    connect(text_, &QPlainTextEdit::textChanged, this, touched);
    connect(clauses_, &QLineEdit::textEdited, this, touched);
    connect(frames_, &QLineEdit::textEdited, this, touched);
    connect(action_, &QPlainTextEdit::textChanged, this, touched);
    connect(responsible_, &QLineEdit::textEdited, this, touched);
    connect(due_, &QLineEdit::textEdited, this, touched);
    connect(notes_, &QPlainTextEdit::textChanged, this, touched);
    connect(apply_, &QPushButton::clicked, this, &FindingEditor::applyRequested);
    connect(revert_, &QPushButton::clicked, this, [this] { setFinding(current_, frame_index_); });
    clear();
}

QString FindingEditor::statusName(core::FindingStatus status) {
    switch (status) {
        case core::FindingStatus::Open: return tr("Open");
        case core::FindingStatus::Confirmed: return tr("Confirmed");
        case core::FindingStatus::FalseAlarm: return tr("False alarm");
        case core::FindingStatus::Resolved: return tr("Resolved");
    }
    return {};
}

QString FindingEditor::categoryName(core::HazardCategory category) {
    switch (category) {
        case core::HazardCategory::Falls: return tr("Falls");
        case core::HazardCategory::Housekeeping: return tr("Housekeeping");
        case core::HazardCategory::Ppe: return tr("PPE");
        case core::HazardCategory::Electrical: return tr("Electrical");
        case core::HazardCategory::StruckBy: return tr("Struck-by");
        case core::HazardCategory::Other: return tr("Other");
    }
    return {};
}

QString FindingEditor::categoryName(const std::string& category) {
    if (const auto known = core::fromString<core::HazardCategory>(category)) return categoryName(*known);
    return QString::fromStdString(category);
}

void FindingEditor::retranslate() {
    for (int i = 0; i < status_->count(); ++i)
        status_->setItemText(i, statusName(static_cast<core::FindingStatus>(status_->itemData(i).toInt())));
    {
        // The category box is editable: keep a category the inspector typed, and do not
        // count the new words as an edit.
        const QSignalBlocker block(category_);
        const QString typed = category_->currentText();
        const bool typed_own = category_->findText(typed) < 0;
        for (int i = 0; i < category_->count(); ++i)
            category_->setItemText(i, categoryName(static_cast<core::HazardCategory>(category_->itemData(i).toInt())));
        if (typed_own) category_->setEditText(typed);
    }
    severity_->setSpecialValueText(tr("unknown"));
    severity_->setToolTip(tr("1 minor ... 5 critical; 4 and 5 are unsafe"));
    clauses_->setPlaceholderText(tr("29 CFR or site policy, e.g. 1926.1053(b)(1), SITE-4(b)"));
    frames_->setPlaceholderText(tr("frame numbers, e.g. 15, 16"));
    due_->setPlaceholderText(tr("YYYY-MM-DD"));
    apply_->setText(tr("Apply"));
    apply_->setToolTip(tr("Save the changes now (every change is saved and can be undone)"));
    revert_->setText(tr("Revert"));
    title_label_->setText(tr("Title"));
    status_label_->setText(tr("Status"));
    severity_label_->setText(tr("Severity"));
    category_label_->setText(tr("Category"));
    text_label_->setText(tr("Description"));
    clauses_label_->setText(tr("Citations"));
    frames_label_->setText(tr("Frames"));
    action_label_->setText(tr("Corrective action"));
    responsible_label_->setText(tr("Responsible"));
    due_label_->setText(tr("Due date"));
    notes_label_->setText(tr("Inspector's notes"));
    notes_->setPlaceholderText(tr("What you saw on site, who you told, what was agreed"));
    showOrigin();
}

void FindingEditor::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(event);
}

void FindingEditor::showOrigin() {
    if (current_.id == 0) {
        origin_->setText(tr("Select a finding to edit it."));
        return;
    }
    origin_->setText(current_.origin == core::FindingOrigin::Human ? tr("Added by the inspector")
                     : current_.locked         ? tr("Drafted by the model, edited by the inspector (kept on regeneration)")
                                               : tr("Drafted by the model"));
}

void FindingEditor::setModified(bool m) {
    modified_ = m;
    apply_->setEnabled(m && current_.id != 0);
    revert_->setEnabled(m && current_.id != 0);
}

void FindingEditor::clear() {
    current_ = {};
    for (QLineEdit* e : {title_, clauses_, frames_, responsible_, due_}) e->clear();
    text_->clear();
    action_->clear();
    notes_->clear();
    showOrigin();
    setEnabled(false);
    setModified(false);
}

void FindingEditor::setFinding(const core::FindingRecord& f, const std::map<core::Id, int>& frame_index) {
    current_ = f;
    frame_index_ = frame_index;
    setEnabled(true);
    showOrigin();
    title_->setText(QString::fromStdString(f.title));
    status_->setCurrentIndex(std::max(0, status_->findData(static_cast<int>(f.status))));
    severity_->setValue(f.severity);
    const auto known = core::fromString<core::HazardCategory>(f.category);
    const int cat = known ? category_->findData(static_cast<int>(*known)) : -1;
    if (cat >= 0) category_->setCurrentIndex(cat);
    else category_->setEditText(QString::fromStdString(f.category));
    text_->setPlainText(QString::fromStdString(f.text));
    QStringList clauses, frames;
    for (const auto& c : f.clause_ids) clauses << QString::fromStdString(c);
    for (core::Id id : f.frame_ids) {
        auto it = frame_index.find(id);
        if (it != frame_index.end()) frames << QString::number(it->second);
    }
    clauses_->setText(clauses.join(", "));
    frames_->setText(frames.join(", "));
    action_->setPlainText(QString::fromStdString(f.corrective_action));
    responsible_->setText(QString::fromStdString(f.responsible));
    due_->setText(QString::fromStdString(f.due_date));
    notes_->setPlainText(QString::fromStdString(f.notes));
    setModified(false);
}

core::FindingRecord FindingEditor::edited(bool* ok, QString* error) const {
    core::FindingRecord f = current_;
    *ok = false;
    f.title = title_->text().trimmed().toStdString();
    if (f.title.empty()) {
        *error = tr("Give the finding a title.");
        return f;
    }
    f.status = static_cast<core::FindingStatus>(status_->currentData().toInt());
    f.severity = severity_->value();
    const int cat = category_->findText(category_->currentText());
    f.category = cat >= 0 ? core::toString(static_cast<core::HazardCategory>(category_->itemData(cat).toInt()))
                          : category_->currentText().trimmed().toLower().toStdString();
    f.text = text_->toPlainText().toStdString();
    f.clause_ids.clear();
    for (const auto& c : clauses_->text().split(QRegularExpression("[,;]"), Qt::SkipEmptyParts))
        if (!c.trimmed().isEmpty()) f.clause_ids.push_back(c.trimmed().toStdString());
    f.frame_ids.clear();
    for (const auto& part : frames_->text().split(QRegularExpression("[,; ]"), Qt::SkipEmptyParts)) {
        bool is_num = false;
        const int index = part.toInt(&is_num);
        core::Id id = 0;
        for (const auto& [fid, idx] : frame_index_)
            if (idx == index) id = fid;
        if (!is_num || id == 0) {
            *error = tr("There is no frame %1 in this inspection.").arg(part);
            return f;
        }
        if (std::find(f.frame_ids.begin(), f.frame_ids.end(), id) == f.frame_ids.end()) f.frame_ids.push_back(id);
    }
    f.corrective_action = action_->toPlainText().toStdString();
    f.responsible = responsible_->text().trimmed().toStdString();
    const QString due = due_->text().trimmed();
    if (!due.isEmpty() && !QDate::fromString(due, Qt::ISODate).isValid()) {
        *error = tr("Write the due date as YYYY-MM-DD, or leave it empty.");
        return f;
    }
    f.due_date = due.toStdString();
    f.notes = notes_->toPlainText().toStdString();
    *ok = true;
    return f;
}

}  // namespace sitewalk::gui
