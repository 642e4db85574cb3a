#pragma once
// The detail editor of one finding: every field, frames by index and citations by clause
// id. It edits a copy; applyRequested() hands the edited record to the review panel.
// GUI thread only.
#include <QWidget>
#include <map>
#include <string>

#include "core/store/records.hpp"

class QLineEdit;
class QComboBox;
class QSpinBox;
class QPlainTextEdit;
class QPushButton;
class QLabel;

namespace sitewalk::gui {

class FindingEditor : public QWidget {
    Q_OBJECT
public:
    explicit FindingEditor(QWidget* parent = nullptr);

    // `frame_index` maps frame ids to capture indices (the editor shows indices).
    void setFinding(const core::FindingRecord& f, const std::map<core::Id, int>& frame_index);
    void clear();
    // The record with the form's values; `ok` false (and `error` set) when a field is bad.
    core::FindingRecord edited(bool* ok, QString* error) const;
    bool isModified() const { return modified_; }

    // For tests and wiring.
    QLineEdit* titleEdit() const { return title_; }
    QComboBox* statusBox() const { return status_; }
    QSpinBox* severityBox() const { return severity_; }
    QLineEdit* framesEdit() const { return frames_; }
    QPushButton* applyButton() const { return apply_; }

    // A finding's status and category in the interface language.
    static QString statusName(core::FindingStatus status);
    static QString categoryName(core::HazardCategory category);
    // A category that is not a HazardCategory's word (the inspector's own) is shown as written.
    static QString categoryName(const std::string& category);

signals:
    void applyRequested();

protected:
    void changeEvent(QEvent* event) override;

private:
    void setModified(bool m);
    void retranslate();  // every text, again on a language switch (the form's edits are kept)
    void showOrigin();

    core::FindingRecord current_;
    std::map<core::Id, int> frame_index_;
    bool modified_ = false;
    QLabel* origin_;
    QLineEdit* title_;
    QComboBox* status_;
    QSpinBox* severity_;
    QComboBox* category_;
    QPlainTextEdit* text_;
    QLineEdit* clauses_;
    QLineEdit* frames_;
    QPlainTextEdit* action_;
    QLineEdit* responsible_;
    QLineEdit* due_;
    QPlainTextEdit* notes_;
    QPushButton* apply_;
    QPushButton* revert_;
    QLabel *title_label_, *status_label_, *severity_label_, *category_label_, *text_label_, *clauses_label_,
        *frames_label_, *action_label_, *responsible_label_, *due_label_, *notes_label_;
};

}  // namespace sitewalk::gui
