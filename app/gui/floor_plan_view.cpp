#include "app/gui/floor_plan_view.hpp"

#include <QEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace sitewalk::gui {

namespace {
constexpr double kMargin = 28;        // pixels around the plan (the scale bar sits in it)
constexpr double kMarkerRadius = 11;  // pixels
}  // namespace

FloorPlanView::FloorPlanView(QWidget* parent) : QWidget(parent) {
    setObjectName("floorPlanView");
    setMinimumSize(240, 180);
    setMouseTracking(false);
}

void FloorPlanView::setPlan(std::optional<core::review::FloorPlan> plan) {
    plan_ = std::move(plan);
    update();
}

std::optional<FloorPlanView::Fit> FloorPlanView::fit() const {
    if (!plan_ || plan_->plan.empty()) return std::nullopt;
    const auto lo = plan_->plan.minCorner(), hi = plan_->plan.maxCorner();
    const double w = std::max(hi.x - lo.x, 1e-3), h = std::max(hi.y - lo.y, 1e-3);
    const double room_w = std::max(1.0, width() - 2 * kMargin), room_h = std::max(1.0, height() - 2 * kMargin);
    Fit f;
    f.scale = std::min(room_w / w, room_h / h);
    f.x0 = lo.x;
    f.y0 = lo.y;
    // Centred in the widget.
    f.left = (width() - w * f.scale) / 2;
    f.bottom = height() - (height() - h * f.scale) / 2;
    return f;
}

std::optional<QPointF> FloorPlanView::markerPosition(int number) const {
    const auto f = fit();
    const auto* m = plan_ ? plan_->marker(number) : nullptr;
    if (!f || !m) return std::nullopt;
    return (*f)(m->at.x, m->at.y);
}

void FloorPlanView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), QColor(250, 250, 247));
    const auto f = fit();
    if (!f) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
                   plan_ ? tr("No frame of this inspection has a position, so there is no plan to draw.")
                         : tr("Open an inspection to see its floor plan."));
        return;
    }
    const auto& fp = *plan_;
    // Walls and fixed objects: the grid's occupied cells, merged into rectangles.
    if (fp.grid) {
        const auto& g = *fp.grid;
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(70, 72, 76));
        for (const auto& r : fp.walls) {
            const QPointF a = (*f)(g.origin_x + r.x * g.resolution, g.origin_y + (r.y + r.h) * g.resolution);
            const QPointF b = (*f)(g.origin_x + (r.x + r.w) * g.resolution, g.origin_y + r.y * g.resolution);
            p.drawRect(QRectF(a, b));
        }
    }
    // The path walked.
    const auto& path = fp.plan.trajectory();
    if (path.size() >= 2) {
        QPainterPath line((*f)(path.front().x, path.front().y));
        for (const auto& pt : path) line.lineTo((*f)(pt.x, pt.y));
        p.setBrush(Qt::NoBrush);
        p.setPen(QPen(QColor(30, 110, 220), 2.0));
        p.drawPath(line);
        p.setBrush(QColor(30, 110, 220));
        p.drawEllipse((*f)(path.front().x, path.front().y), 4, 4);
    }
    // The findings: a ring for the place's uncertainty, a numbered disc at the place (grey for
    // a false alarm, hollow where only the robot's position is known).
    QFont number_font = font();
    number_font.setBold(true);
    number_font.setPointSizeF(std::max(7.0, font().pointSizeF() * 0.85));
    p.setFont(number_font);
    for (const auto& m : fp.markers) {
        const QPointF c = (*f)(m.at.x, m.at.y);
        const QColor colour = m.false_alarm ? QColor(120, 120, 120) : QColor(200, 30, 30);
        if (m.radius_m > 0) {
            p.setPen(QPen(colour, 1.0, Qt::DashLine));
            p.setBrush(Qt::NoBrush);
            const double r = m.radius_m * f->scale;
            p.drawEllipse(c, r, r);
        }
        p.setPen(QPen(colour, 2.0));
        p.setBrush(m.placed ? QBrush(colour) : QBrush(Qt::white));
        p.drawEllipse(c, kMarkerRadius, kMarkerRadius);
        p.setPen(m.placed ? Qt::white : colour);
        p.drawText(QRectF(c.x() - kMarkerRadius, c.y() - kMarkerRadius, 2 * kMarkerRadius, 2 * kMarkerRadius),
                   Qt::AlignCenter, QString::number(m.number));
    }
    // A scale bar (a round length near a fifth of the width) and the map's "up".
    const double bar_m = core::review::scaleBarMetres(fp.plan, {0, 0, width() - 2 * kMargin, height() - 2 * kMargin, true});
    const double bar_px = bar_m * f->scale;
    const QPointF s0(kMargin, height() - kMargin / 2);
    p.setFont(font());
    p.setPen(QPen(QColor(40, 40, 40), 2.0));
    p.drawLine(s0, s0 + QPointF(bar_px, 0));
    p.drawLine(s0 + QPointF(0, -4), s0 + QPointF(0, 4));
    p.drawLine(s0 + QPointF(bar_px, -4), s0 + QPointF(bar_px, 4));
    p.drawText(QPointF(s0.x() + bar_px + 6, s0.y() + 4), tr("%1 m").arg(bar_m, 0, 'g', 3));
    const QPointF up(width() - kMargin, kMargin + 18);
    p.drawLine(up, up + QPointF(0, -18));
    p.drawLine(up + QPointF(0, -18), up + QPointF(-4, -11));
    p.drawLine(up + QPointF(0, -18), up + QPointF(4, -11));
    p.drawText(QRectF(up.x() - 40, up.y() + 2, 80, 16), Qt::AlignHCenter | Qt::AlignTop, tr("map +y"));
}

void FloorPlanView::mousePressEvent(QMouseEvent* event) {
    if (!plan_) return;
    const QPointF at = event->position();
    int best = 0;
    double best_d = kMarkerRadius + 4;
    for (const auto& m : plan_->markers)
        if (const auto c = markerPosition(m.number)) {
            const double d = std::hypot(c->x() - at.x(), c->y() - at.y());
            if (d <= best_d) {
                best_d = d;
                best = m.number;
            }
        }
    if (best > 0) emit findingClicked(best);
}

void FloorPlanView::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) update();
    QWidget::changeEvent(event);
}

}  // namespace sitewalk::gui
