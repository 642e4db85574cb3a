#pragma once
// The built-in report panel: the report's findings as a list (one line per finding, with
// its "4.n" label, severity and frame count). Selecting a line asks for its trace. The
// review engineer's findings editor replaces it when present (MainWindow::setReportWidget).
// GUI thread only.
#include <QWidget>
#include <vector>

#include "core/store/records.hpp"

class QListWidget;
class QLabel;

namespace sitewalk::gui {

class FindingsPanel : public QWidget {
    Q_OBJECT
public:
    explicit FindingsPanel(QWidget* parent = nullptr);

    void setFindings(const std::vector<core::FindingRecord>& findings, const QString& report_text = {});
    int count() const;
    // Selects the row of the n-th finding (0-based), as a click would.
    void selectRow(int row);
    QListWidget* list() const { return list_; }

signals:
    // entry_number is 1-based (the "4.n" label).
    void findingSelected(core::Id finding_id, int entry_number);

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    QListWidget* list_;
    QLabel* header_;
    std::vector<core::FindingRecord> findings_;
};

}  // namespace sitewalk::gui
