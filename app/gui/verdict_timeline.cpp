#include "app/gui/verdict_timeline.hpp"

#include <QHelpEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace sitewalk::gui {
namespace {
constexpr double kMinCell = 0.02, kMaxCell = 48;

// Which verdict a pixel column shows when it covers several frames: the most serious.
int rank(const FrameVerdict& f) {
    switch (f.verdict) {
        case Verdict::Unsafe: return 10 + f.severity;
        case Verdict::Failed: return 3;
        case Verdict::Pending: return 1;
        case Verdict::Skipped: return 0;
        case Verdict::Safe: return 2;
    }
    return 0;
}
}  // namespace

VerdictTimeline::VerdictTimeline(QWidget* parent) : QWidget(parent) {
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setAccessibleName(tr("Verdict timeline"));
    setMaximumHeight(240);  // a strip, not a panel: the dock stays short
    // paintEvent fills the whole widget: the dock and window behind need no repaint per frame.
    setAttribute(Qt::WA_OpaquePaintEvent);
    scroll_ = new QScrollBar(Qt::Horizontal, this);
    connect(scroll_, &QScrollBar::valueChanged, this, &VerdictTimeline::updateStrip);
}

QColor VerdictTimeline::colourFor(const FrameVerdict& f) {
    switch (f.verdict) {
        case Verdict::Pending: return {150, 150, 150};
        case Verdict::Skipped: return {214, 218, 222};  // paler than pending: nothing to wait for
        case Verdict::Safe: return {46, 160, 67};
        case Verdict::Failed: return {60, 60, 190};
        case Verdict::Unsafe: {
            // Severity 4 orange-red to 5 deep red; lower "unsafe" (human override) lighter.
            const int s = std::clamp(f.severity, 1, 5);
            static const QColor kShades[] = {{250, 200, 90}, {245, 170, 70}, {240, 130, 50},
                                             {220, 70, 40}, {150, 15, 25}};
            return kShades[s - 1];
        }
    }
    return Qt::black;
}

void VerdictTimeline::setFrames(std::vector<FrameVerdict> frames) {
    frames_ = std::move(frames);
    position_of_.clear();
    for (int i = 0; i < static_cast<int>(frames_.size()); ++i) position_of_[frames_[i].frame_id] = i;
    if (fit_) zoomToFit();
    updateScrollRange();
    updateStrip();
}

void VerdictTimeline::upsertFrame(const FrameVerdict& frame) {
    const auto it = position_of_.find(frame.frame_id);
    if (it != position_of_.end()) {
        frames_[it->second] = frame;
    } else {
        position_of_[frame.frame_id] = static_cast<int>(frames_.size());
        frames_.push_back(frame);
        if (fit_) zoomToFit();
        updateScrollRange();
        // Follow the newest frame when the view was at the end.
        if (scroll_->value() >= scroll_->maximum() - static_cast<int>(cell_width_) - 1)
            scroll_->setValue(scroll_->maximum());
    }
    updateStrip();
}

void VerdictTimeline::setCellWidth(double px) {
    const double old = cell_width_;
    cell_width_ = std::clamp(px, kMinCell, kMaxCell);
    fit_ = false;
    // Keep the centre of the view on the same frame.
    const double centre = (scroll_->value() + width() / 2.0) / old;
    updateScrollRange();
    scroll_->setValue(static_cast<int>(centre * cell_width_ - width() / 2.0));
    updateStrip();
}

void VerdictTimeline::zoomToFit() {
    const int n = std::max<int>(1, static_cast<int>(frames_.size()));
    cell_width_ = std::clamp(static_cast<double>(std::max(1, width())) / n, kMinCell, kMaxCell);
    fit_ = true;
    updateScrollRange();
    updateStrip();
}

void VerdictTimeline::updateScrollRange() {
    const double content = cell_width_ * static_cast<double>(frames_.size());
    scroll_->setRange(0, std::max(0, static_cast<int>(std::ceil(content)) - width()));
    scroll_->setPageStep(std::max(1, width()));
    scroll_->setSingleStep(std::max(1, static_cast<int>(cell_width_)));
    // Shown only when there is something to scroll to (as Qt's "as needed" scroll bars): the
    // bar is the costliest widget to paint (see updateStrip()), so it is not painted for nothing.
    scroll_->setVisible(scroll_->maximum() > 0);
}

void VerdictTimeline::updateStrip() {
    // Only the cells: update() would repaint the scroll bar below them too (on every new
    // frame), and the Fusion scroll bar is the costliest thing the GUI thread paints (its
    // rotated gradient is filled by Qt's raster helper threads, which the GUI thread waits
    // for; under load that wait reached 50 ms). The scroll bar repaints itself when it changes.
    update(0, 0, width(), stripHeight());
}

int VerdictTimeline::stripHeight() const { return height() - scroll_->sizeHint().height(); }

int VerdictTimeline::positionAt(int x) const {
    if (frames_.empty()) return -1;
    const int p = static_cast<int>(std::floor((x + scroll_->value()) / cell_width_));
    return (p >= 0 && p < static_cast<int>(frames_.size())) ? p : -1;
}

void VerdictTimeline::ensureVisible(int position) {
    const double left = position * cell_width_, right = left + cell_width_;
    if (left < scroll_->value()) scroll_->setValue(static_cast<int>(left));
    else if (right > scroll_->value() + width()) scroll_->setValue(static_cast<int>(right) - width());
}

void VerdictTimeline::selectFrame(core::Id frame_id, bool emit_signal) {
    selected_ = frame_id;
    const auto it = position_of_.find(frame_id);
    if (it != position_of_.end()) ensureVisible(it->second);
    updateStrip();
    if (emit_signal) emit frameSelected(frame_id);
}

void VerdictTimeline::paintEvent(QPaintEvent*) {
    QPainter p(this);
    const int h = stripHeight();
    p.fillRect(rect(), palette().base());
    const int n = static_cast<int>(frames_.size());
    if (n == 0) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(QRect(0, 0, width(), h), Qt::AlignCenter, tr("No frames yet"));
        painted_ = {-1, -1};
        return;
    }
    const int offset = scroll_->value();
    const int first = std::clamp(static_cast<int>(offset / cell_width_), 0, n - 1);
    const int last = std::clamp(static_cast<int>((offset + width()) / cell_width_), 0, n - 1);
    painted_ = {first, last};
    const int top = 4, bottom = h - 14;
    if (cell_width_ >= 1.0) {
        const bool gaps = cell_width_ >= 4;
        for (int i = first; i <= last; ++i) {
            const double x = i * cell_width_ - offset;
            QRectF cell(x, top, cell_width_ - (gaps ? 1 : 0), bottom - top);
            p.fillRect(cell, colourFor(frames_[static_cast<std::size_t>(i)]));
        }
    } else {
        // Several frames per pixel column: draw the worst of each column.
        for (int x = 0; x < width(); ++x) {
            const int a = static_cast<int>((offset + x) / cell_width_);
            const int b = std::min(n - 1, static_cast<int>((offset + x + 1) / cell_width_));
            if (a >= n) break;
            int worst = a;
            for (int i = a + 1; i <= b; ++i)
                if (rank(frames_[static_cast<std::size_t>(i)]) > rank(frames_[static_cast<std::size_t>(worst)]))
                    worst = i;
            p.fillRect(QRect(x, top, 1, bottom - top), colourFor(frames_[static_cast<std::size_t>(worst)]));
        }
    }
    // Time ticks: about one label every 120 px.
    p.setPen(palette().color(QPalette::Text));
    QFont f = font();
    f.setPointSizeF(std::max(6.0, f.pointSizeF() * 0.8));
    p.setFont(f);
    const int every = std::max(1, static_cast<int>(120 / cell_width_));
    for (int i = (first / every) * every; i <= last; i += every) {
        const int x = static_cast<int>(i * cell_width_ - offset);
        p.drawLine(x, bottom, x, bottom + 3);
        p.drawText(x + 2, h - 2, formatTime(frames_[static_cast<std::size_t>(i)].t_seconds));
    }
    // Selection
    const auto it = position_of_.find(selected_);
    if (it != position_of_.end()) {
        const double x = it->second * cell_width_ - offset;
        p.setPen(QPen(palette().color(QPalette::Highlight), 3));
        p.setBrush(Qt::NoBrush);
        p.drawRect(QRectF(x - 1, 1, std::max(3.0, cell_width_ + 1), bottom - 1));
    }
    if (hasFocus()) {
        p.setPen(QPen(palette().color(QPalette::Highlight), 1, Qt::DotLine));
        p.drawRect(rect().adjusted(0, 0, -1, -1));
    }
}

void VerdictTimeline::resizeEvent(QResizeEvent*) {
    scroll_->setGeometry(0, height() - scroll_->sizeHint().height(), width(), scroll_->sizeHint().height());
    if (fit_) zoomToFit();
    updateScrollRange();
}

void VerdictTimeline::mousePressEvent(QMouseEvent* event) {
    setFocus(Qt::MouseFocusReason);
    if (event->position().y() > stripHeight()) return;
    const int p = positionAt(static_cast<int>(event->position().x()));
    if (p >= 0) selectFrame(frames_[static_cast<std::size_t>(p)].frame_id, true);
}

void VerdictTimeline::mouseMoveEvent(QMouseEvent* event) {
    if (event->buttons() & Qt::LeftButton) mousePressEvent(event);
}

bool VerdictTimeline::event(QEvent* event) {
    if (event->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(event);
        const int p = positionAt(help->pos().x());
        if (p < 0) {
            QToolTip::hideText();
            return true;
        }
        const auto& f = frames_[static_cast<std::size_t>(p)];
        QString text = tr("Frame %1 at %2: %3").arg(f.index).arg(formatTime(f.t_seconds), verdictName(f.verdict));
        if (f.verdict == Verdict::Unsafe || f.verdict == Verdict::Safe) text += tr(" (severity %1)").arg(f.severity);
        if (f.overridden) text += tr(", set by a person");
        // A skip's reason is the console's own sentence: said in the language of the moment.
        const QString reason = f.verdict == Verdict::Skipped && !f.overridden ? skippedReason() : f.reason;
        if (!reason.isEmpty()) text += QStringLiteral("\n") + reason;
        QToolTip::showText(help->globalPos(), text, this);
        return true;
    }
    return QWidget::event(event);
}

void VerdictTimeline::wheelEvent(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;
    if (event->modifiers() & Qt::ControlModifier) {
        // Zoom around the frame under the cursor.
        const double x = event->position().x();
        const double frame_at = (scroll_->value() + x) / cell_width_;
        cell_width_ = std::clamp(cell_width_ * std::pow(1.25, steps), kMinCell, kMaxCell);
        fit_ = false;
        updateScrollRange();
        scroll_->setValue(static_cast<int>(frame_at * cell_width_ - x));
        updateStrip();
    } else {
        scroll_->setValue(scroll_->value() - static_cast<int>(steps * std::max(20.0, cell_width_ * 5)));
    }
    event->accept();
}

void VerdictTimeline::keyPressEvent(QKeyEvent* event) {
    const int n = static_cast<int>(frames_.size());
    const auto it = position_of_.find(selected_);
    int pos = it != position_of_.end() ? it->second : -1;
    switch (event->key()) {
        case Qt::Key_Left: pos = std::max(0, pos - 1); break;
        case Qt::Key_Right: pos = std::min(n - 1, pos + 1); break;
        case Qt::Key_Home: pos = 0; break;
        case Qt::Key_End: pos = n - 1; break;
        case Qt::Key_Plus:
        case Qt::Key_Equal: setCellWidth(cell_width_ * 1.5); return;
        case Qt::Key_Minus: setCellWidth(cell_width_ / 1.5); return;
        case Qt::Key_0: zoomToFit(); return;
        default: QWidget::keyPressEvent(event); return;
    }
    if (pos >= 0 && pos < n) selectFrame(frames_[static_cast<std::size_t>(pos)].frame_id, true);
}

}  // namespace sitewalk::gui
