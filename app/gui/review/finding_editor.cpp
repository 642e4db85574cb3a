#include "app/gui/review/finding_editor.hpp"

#include <QComboBox>
#include <QDate>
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
    status_->addItem(tr("Open"), "open");
    status_->addItem(tr("Confirmed"), "confirmed");
    status_->addItem(tr("False alarm"), "false_alarm");
    status_->addItem(tr("Resolved"), "resolved");
    severity_ = new QSpinBox(this);
    severity_->setRange(0, 5);
    severity_->setSpecialValueText(tr("unknown"));
    severity_->setToolTip(tr("1 minor ... 5 critical; 4 and 5 are unsafe"));
    category_ = new QComboBox(this);
    category_->setEditable(true);
    category_->addItem(tr("Falls"), "falls");
    category_->addItem(tr("Housekeeping"), "housekeeping");
    category_->addItem(tr("PPE"), "ppe");
    category_->addItem(tr("Electrical"), "electrical");
    category_->addItem(tr("Struck-by"), "struck_by");
    category_->addItem(tr("Other"), "other");
    text_ = new QPlainTextEdit(this);
    text_->setMinimumHeight(60);
    clauses_ = new QLineEdit(this);
    clauses_->setPlaceholderText(tr("e.g. 1926.1053(b)(1), 1926.100(a)"));
    frames_ = new QLineEdit(this);
    frames_->setPlaceholderText(tr("frame numbers, e.g. 15, 16"));
    action_ = new QPlainTextEdit(this);
    action_->setMinimumHeight(40);
    responsible_ = new QLineEdit(this);
    due_ = new QLineEdit(this);
    due_->setPlaceholderText(tr("YYYY-MM-DD"));
    apply_ = new QPushButton(tr("Apply"), this);
    apply_->setToolTip(tr("Save the changes now (every change is saved and can be undone)"));
    revert_ = new QPushButton(tr("Revert"), this);

    form->addRow(origin_);
    form->addRow(tr("Title"), title_);
    form->addRow(tr("Status"), status_);
    form->addRow(tr("Severity"), severity_);
    form->addRow(tr("Category"), category_);
    form->addRow(tr("Description"), text_);
    form->addRow(tr("OSHA citations"), clauses_);
    form->addRow(tr("Frames"), frames_);
    form->addRow(tr("Corrective action"), action_);
    form->addRow(tr("Responsible"), responsible_);
    form->addRow(tr("Due date"), due_);
    auto* buttons = new QHBoxLayout;
    buttons->addStretch();
    buttons->addWidget(revert_);
    buttons->addWidget(apply_);
    form->addRow(buttons);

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
    connect(apply_, &QPushButton::clicked, this, &FindingEditor::applyRequested);
    connect(revert_, &QPushButton::clicked, this, [this] { setFinding(current_, frame_index_); });
    clear();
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
    origin_->setText(tr("Select a finding to edit it."));
    setEnabled(false);
    setModified(false);
}

void FindingEditor::setFinding(const core::FindingRecord& f, const std::map<core::Id, int>& frame_index) {
    current_ = f;
    frame_index_ = frame_index;
    setEnabled(true);
    origin_->setText(f.origin == "human" ? tr("Added by the inspector")
                     : f.locked         ? tr("Drafted by the model, edited by the inspector (kept on regeneration)")
                                        : tr("Drafted by the model"));
    title_->setText(QString::fromStdString(f.title));
    status_->setCurrentIndex(std::max(0, status_->findData(QString::fromStdString(f.status))));
    severity_->setValue(f.severity);
    const int cat = category_->findData(QString::fromStdString(f.category));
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
    f.status = status_->currentData().toString().toStdString();
    f.severity = severity_->value();
    const int cat = category_->findText(category_->currentText());
    f.category = cat >= 0 ? category_->itemData(cat).toString().toStdString()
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
    *ok = true;
    return f;
}

}  // namespace sitewalk::gui
