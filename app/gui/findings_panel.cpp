#include "app/gui/findings_panel.hpp"

#include <QEvent>
#include <QLabel>
#include <QListWidget>
#include <QVBoxLayout>

#include "app/gui/map_scene.hpp"
#include "app/gui/trace_labels.hpp"

namespace sitewalk::gui {

FindingsPanel::FindingsPanel(QWidget* parent) : QWidget(parent) {
    header_ = new QLabel(this);
    header_->setWordWrap(true);
    list_ = new QListWidget(this);
    list_->setObjectName("findingsList");
    list_->setWordWrap(true);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(header_);
    layout->addWidget(list_, 1);
    connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
        if (row >= 0 && row < static_cast<int>(findings_.size()))
            emit findingSelected(findings_[static_cast<std::size_t>(row)].id, row + 1);
    });
    retranslate();
}

void FindingsPanel::retranslate() {
    header_->setText(findings_.empty() ? tr("No report yet. Findings appear here when the report is written.")
                                       : tr("%n finding(s). Select one to trace it.", nullptr,
                                            static_cast<int>(findings_.size())));
    for (int i = 0; i < list_->count() && i < static_cast<int>(findings_.size()); ++i) {
        const auto& f = findings_[static_cast<std::size_t>(i)];
        list_->item(i)->setText(tr("%1  %2  (severity %3, %n frame(s))", nullptr, static_cast<int>(f.frame_ids.size()))
                                    .arg(reportEntryLabel(i + 1), QString::fromStdString(f.title))
                                    .arg(f.severity));
    }
}

void FindingsPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(event);
}

void FindingsPanel::setFindings(const std::vector<core::FindingRecord>& findings, const QString& report_text) {
    const QSignalBlocker block(list_);
    findings_ = findings;
    list_->clear();
    for (const auto& f : findings_) {
        auto* item = new QListWidgetItem(list_);
        const Rgb c = severityColour(f.severity);
        item->setData(Qt::DecorationRole, QColor(c.r, c.g, c.b));
        item->setToolTip(QString::fromStdString(f.text));
    }
    list_->setToolTip(report_text.left(2000));
    retranslate();
}

int FindingsPanel::count() const { return list_->count(); }

void FindingsPanel::selectRow(int row) { list_->setCurrentRow(row); }

}  // namespace sitewalk::gui
