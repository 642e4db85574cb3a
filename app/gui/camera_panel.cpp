#include "app/gui/camera_panel.hpp"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <vector>

#include "app/gui/verdict_timeline.hpp"

namespace sitewalk::gui {

CameraPanel::CameraPanel(QWidget* parent) : QWidget(parent) {
    setMinimumSize(160, 120);
    setAccessibleName(tr("Camera"));
    // paintEvent fills every pixel: the dock and window behind need no repaint per frame.
    setAttribute(Qt::WA_OpaquePaintEvent);
}

void CameraPanel::showFrame(const QImage& image, const FrameVerdict& verdict, bool live,
                            const std::optional<HazardBox>& box) {
    image_ = image;
    verdict_ = verdict;
    live_ = live;
    box_ = box;
    update();
}

QRect CameraPanel::frameRect() const {
    if (image_.isNull()) return {};
    const QSize fitted = image_.size().scaled(size(), Qt::KeepAspectRatio);
    return {QPoint((width() - fitted.width()) / 2, (height() - fitted.height()) / 2), fitted};
}

void CameraPanel::clearFrame() {
    image_ = QImage();
    verdict_ = {};
    box_.reset();
    live_verdict_ = {};
    update();
}

void CameraPanel::setLiveVerdict(const FrameVerdict& verdict) {
    // Keep showing the last real answer over a frame still waiting or skipped as a near-duplicate.
    if (verdict.verdict == Verdict::Pending || verdict.verdict == Verdict::Skipped) return;
    live_verdict_ = verdict;
    if (live_) update();
}

void CameraPanel::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), Qt::black);
    if (image_.isNull()) {
        p.setPen(Qt::lightGray);
        p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, tr("No camera frame yet"));
        return;
    }
    const QRect target = frameRect();
    p.drawImage(target, image_);
    std::vector<QRectF> badges;  // what the hazard box must leave readable

    const QColor colour = live_ ? QColor(30, 140, 230) : VerdictTimeline::colourFor(verdict_);
    // Live: the border takes the newest verdict's colour, so the state reads at a glance.
    const bool live_verdict = live_ && live_verdict_.verdict != Verdict::Pending;
    p.setPen(QPen(live_verdict ? VerdictTimeline::colourFor(live_verdict_) : colour, 6));
    p.setBrush(Qt::NoBrush);
    p.drawRect(target.adjusted(3, 3, -3, -3));

    QString badge;
    if (live_)
        badge = verdict_.index >= 0 ? tr("LIVE  frame %1").arg(verdict_.index) : tr("LIVE");
    else if (verdict_.verdict == Verdict::Unsafe || verdict_.verdict == Verdict::Safe)
        badge = tr("%1  severity %2  frame %3  %4")
                    .arg(verdictName(verdict_.verdict).toUpper())
                    .arg(verdict_.severity)
                    .arg(verdict_.index)
                    .arg(formatTime(verdict_.t_seconds));
    else
        badge = tr("%1  frame %2  %3").arg(verdictName(verdict_.verdict).toUpper()).arg(verdict_.index).arg(formatTime(verdict_.t_seconds));
    QFont f = font();
    f.setBold(true);
    f.setPointSizeF(f.pointSizeF() * 1.3);
    p.setFont(f);
    const QRect text = p.fontMetrics().boundingRect(badge).adjusted(-8, -4, 8, 4);
    QRect box(target.topLeft() + QPoint(10, 10), text.size());
    p.setPen(Qt::NoPen);
    p.setBrush(colour);
    p.drawRoundedRect(box, 4, 4);
    badges.push_back(QRectF(box));
    p.setPen(colour.lightness() > 150 ? Qt::black : Qt::white);
    p.drawText(box, Qt::AlignCenter, badge);

    if (live_verdict) {
        const QString last = live_verdict_.verdict == Verdict::Failed
                                 ? tr("Last analysed: %1  frame %2")
                                       .arg(verdictName(live_verdict_.verdict).toUpper())
                                       .arg(live_verdict_.index)
                                 : tr("Last analysed: %1  severity %2  frame %3")
                                       .arg(verdictName(live_verdict_.verdict).toUpper())
                                       .arg(live_verdict_.severity)
                                       .arg(live_verdict_.index);
        const QColor vc = VerdictTimeline::colourFor(live_verdict_);
        QFont vf = font();
        vf.setBold(true);
        p.setFont(vf);
        const QString shown = p.fontMetrics().elidedText(last, Qt::ElideRight, std::max(40, target.width() - 36));
        QRect vbox(box.bottomLeft() + QPoint(0, 6), p.fontMetrics().boundingRect(shown).adjusted(-8, -4, 8, 4).size());
        p.setPen(Qt::NoPen);
        p.setBrush(vc);
        p.drawRoundedRect(vbox, 4, 4);
        badges.push_back(QRectF(vbox));
        p.setPen(vc.lightness() > 150 ? Qt::black : Qt::white);
        p.drawText(vbox, Qt::AlignCenter, shown);
    }
    const QString reason = live_ ? (live_verdict ? live_verdict_.reason : QString()) : verdict_.reason;
    if (!reason.isEmpty()) {
        QFont rf = font();
        p.setFont(rf);
        const QRect area(target.left() + 10, target.bottom() - 60, target.width() - 20, 50);
        const QRect needed = p.fontMetrics().boundingRect(area, Qt::TextWordWrap | Qt::AlignLeft, reason);
        QRect bg = needed.adjusted(-6, -3, 6, 3);
        bg.moveBottom(target.bottom() - 8);
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(0, 0, 0, 170));
        p.drawRoundedRect(bg, 4, 4);
        p.setPen(Qt::white);
        p.drawText(bg.adjusted(6, 3, -6, -3), Qt::TextWordWrap | Qt::AlignLeft, reason);
        badges.push_back(QRectF(bg));
    }
    if (box_) paintHazardBox(p, QRectF(target), *box_, badges);
}

}  // namespace sitewalk::gui
