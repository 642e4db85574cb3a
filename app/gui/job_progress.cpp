#include "app/gui/job_progress.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>

namespace sitewalk::gui {

JobProgress::JobProgress(QWidget* parent) : QWidget(parent) {
    setObjectName("jobProgress");
    label_ = new QLabel(this);
    bar_ = new QProgressBar(this);
    bar_->setObjectName("jobProgressBar");
    bar_->setMinimumWidth(160);
    bar_->setMaximumWidth(260);
    cancel_ = new QPushButton(this);
    cancel_->setObjectName("jobCancel");
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(label_);
    row->addWidget(bar_);
    row->addWidget(cancel_);
    connect(cancel_, &QPushButton::clicked, this, &JobProgress::cancelRequested);
    hide();
}

void JobProgress::begin(const QString& text, const QString& button) {
    active_ = true;
    label_->setText(text);
    cancel_->setText(button);
    cancel_->setEnabled(true);
    bar_->setRange(0, 0);
    bar_->setValue(0);
    show();
}

void JobProgress::setProgress(int done, int total) {
    if (total > 0) {
        bar_->setRange(0, total);
        bar_->setValue(std::min(done, total));
        bar_->setFormat(QStringLiteral("%v / %m"));
    } else {
        bar_->setRange(0, 0);
    }
}

void JobProgress::setText(const QString& text) { label_->setText(text); }
QString JobProgress::text() const { return label_->text(); }

void JobProgress::end() {
    active_ = false;
    hide();
}

}  // namespace sitewalk::gui
