#include "app/gui/floor_plan_view.hpp"

#include <QCoreApplication>
#include <QEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPointer>
#include <QPolygonF>
#include <QRunnable>
#include <algorithm>
#include <cmath>
#include <set>

#include "app/gui/background.hpp"
#include "app/gui/hazard_icon.hpp"

namespace sitewalk::gui {

namespace {
constexpr double kMargin = 28;        // pixels around the plan (the scale bar sits in it)
constexpr double kMarkerRadius = 11;  // pixels
constexpr double kLegendIcon = 8;     // radius, pixels
constexpr double kNorthBlock = 62;    // the north arrow and its labels, top right (pixels)
const QColor kFindingRed(200, 30, 30);
const QColor kNeutralIcon(70, 72, 76);  // category samples when colour means the register state
const QColor kWalked(30, 110, 220);
const QColor kPlanned(230, 120, 0);
const QColor kRobot(20, 150, 60);

// Legend line kinds.
enum LegendKind { kHeader, kCategory, kState, kRobotLine, kPlannedLine, kWalkedLine };

std::optional<core::HazardCategory> categoryOf(int c) {
    return c < 0 ? std::nullopt : std::optional(static_cast<core::HazardCategory>(c));
}

// The robot: an arrow along its heading on a disc, `r` pixels.
void paintRobot(QPainter& p, QPointF c, double yaw, double r) {
    p.save();
    p.setRenderHint(QPainter::Antialiasing);
    p.translate(c);
    p.rotate(-yaw * 180.0 / M_PI);  // widget y grows downwards
    p.setPen(QPen(Qt::white, 2.0));
    p.setBrush(kRobot);
    p.drawEllipse(QPointF(0, 0), r, r);
    p.setPen(QPen(QColor(10, 40, 20), 1.2));
    p.setBrush(Qt::white);
    p.drawPolygon(QPolygonF{{QPointF(r * 0.95, 0), QPointF(-r * 0.5, -r * 0.6), QPointF(-r * 0.2, 0),
                             QPointF(-r * 0.5, r * 0.6)}});
    p.restore();
}

QPen plannedPen(double w) {
    QPen pen(kPlanned, w, Qt::DashLine, Qt::RoundCap, Qt::RoundJoin);
    return pen;
}
}  // namespace

FloorPlanView::FloorPlanView(QWidget* parent) : QWidget(parent) {
    setObjectName("floorPlanView");
    setMinimumSize(240, 180);
    setMouseTracking(false);
    live_repaint_.setSingleShot(true);
    live_repaint_.setInterval(kLiveRepaintMs);
    connect(&live_repaint_, &QTimer::timeout, this, qOverload<>(&QWidget::update));
}

FloorPlanView::~FloorPlanView() = default;

void FloorPlanView::setPlan(std::optional<core::review::FloorPlan> plan) {
    plan_ = std::move(plan);
    register_.reset();
    register_numbers_.clear();
    selected_number_ = 0;
    selected_place_.reset();
    if (plan_) live_mode_ = false;
    update();
}

void FloorPlanView::setRegister(std::optional<SiteRegisterView> site_register, std::vector<int> finding_numbers) {
    register_ = std::move(site_register);
    register_numbers_ = std::move(finding_numbers);
    if (register_) register_numbers_.resize(register_->marks.size(), 0);
    update();
}

bool FloorPlanView::hasWalls() const {
    if (live_mode_) return !live_image_.isNull();
    return plan_ && !plan_->walls.empty();
}

std::optional<HazardState> FloorPlanView::markerState(int number) const {
    if (!register_ || number <= 0) return std::nullopt;
    for (std::size_t i = 0; i < register_->marks.size(); ++i)
        if (register_numbers_[i] == number) return register_->marks[i].state;
    return std::nullopt;
}

void FloorPlanView::setSelection(int number, std::optional<QPointF> place) {
    selected_number_ = number;
    selected_place_ = place;
    update();
}

void FloorPlanView::setLegendCollapsed(bool on) {
    fold_ = on ? Fold::Folded : Fold::Open;
    update();
}

bool FloorPlanView::legendCollapsed() const {
    const auto l = layout();
    return l ? l->folded : fold_ == Fold::Folded;
}

// ---- live mission ----

void FloorPlanView::startLive() {
    live_mode_ = true;
    live_walked_.clear();
    live_planned_.clear();
    live_robot_.reset();
    live_image_ = QImage();
    update();
}

void FloorPlanView::stopLive() {
    live_mode_ = false;
    update();
}

bool FloorPlanView::showLive() {
    if (live_image_.isNull() && !live_robot_) return false;
    live_mode_ = true;
    update();
    return true;
}

void FloorPlanView::scheduleLiveRepaint() {
    if (live_mode_ && !live_repaint_.isActive()) live_repaint_.start();
}

void FloorPlanView::setLiveRobot(const core::Pose2& pose) {
    live_robot_ = pose;
    // Points closer than 5 cm to the last are left out: the line stays light on long missions.
    const Eigen::Vector3d p(pose.x, pose.y, 0);
    if (live_walked_.empty() || (live_walked_.back() - p).norm() >= 0.05) live_walked_.push_back(p);
    scheduleLiveRepaint();
}

void FloorPlanView::setLivePlannedPath(std::vector<Eigen::Vector3d> path) {
    live_planned_ = std::move(path);
    scheduleLiveRepaint();
}

void FloorPlanView::setLiveCostmap(std::shared_ptr<const core::nav::Costmap2D> costmap) {
    if (!costmap || costmap->empty()) return;
    pending_costmap_ = std::move(costmap);
    if (!converting_) convertNextCostmap();
}

void FloorPlanView::convertNextCostmap() {
    if (!pending_costmap_) return;
    converting_ = true;
    auto costmap = std::move(pending_costmap_);
    pending_costmap_.reset();
    QPointer<FloorPlanView> self(this);
    // On the background pool: one pass over the cells (a 60 m site at 5 cm is 1.4 M of them).
    backgroundPool()->start([self, costmap] {
        enterBackgroundJob();
        const auto& c = *costmap;
        QImage img(c.width(), c.height(), QImage::Format_ARGB32_Premultiplied);
        const QRgb wall = qRgb(70, 72, 76), floor = qRgb(232, 230, 224), near = qRgb(222, 219, 211);
        for (int y = 0; y < c.height(); ++y) {
            auto* row = reinterpret_cast<QRgb*>(img.scanLine(c.height() - 1 - y));  // +y up
            const std::uint8_t* cells = c.data() + c.index(0, y);
            for (int x = 0; x < c.width(); ++x) {
                const std::uint8_t v = cells[x];
                row[x] = v == core::nav::kUnknownCost ? 0u
                         : v >= core::nav::kLethalCost ? wall
                         : v >= core::nav::kInscribedCost ? near
                                                         : floor;
            }
        }
        const QRectF world(c.origin().x(), c.origin().y(), c.width() * c.resolution(), c.height() * c.resolution());
        QMetaObject::invokeMethod(qApp, [self, img = std::move(img), world] {
            if (!self) return;
            self->live_image_ = img;
            self->live_world_ = world;
            ++self->live_images_;
            self->converting_ = false;
            emit self->liveMapShown();
            self->scheduleLiveRepaint();
            self->convertNextCostmap();
        }, Qt::QueuedConnection);
    });
}

// ---- geometry ----

std::optional<std::pair<QPointF, QPointF>> FloorPlanView::worldBox() const {
    QPointF lo, hi;
    bool any = false;
    auto grow = [&](double x, double y) {
        if (!std::isfinite(x) || !std::isfinite(y)) return;
        if (!any) {
            lo = hi = QPointF(x, y);
            any = true;
            return;
        }
        lo = QPointF(std::min(lo.x(), x), std::min(lo.y(), y));
        hi = QPointF(std::max(hi.x(), x), std::max(hi.y(), y));
    };
    if (live_mode_) {
        if (!live_image_.isNull()) {
            grow(live_world_.left(), live_world_.top());
            grow(live_world_.right(), live_world_.bottom());
        }
        if (live_robot_) {
            grow(live_robot_->x - 1, live_robot_->y - 1);
            grow(live_robot_->x + 1, live_robot_->y + 1);
        }
        for (const auto& p : live_planned_) grow(p.x(), p.y());
    } else {
        if (!plan_ || plan_->plan.empty()) return std::nullopt;
        const auto a = plan_->plan.minCorner(), b = plan_->plan.maxCorner();
        grow(a.x, a.y);
        grow(b.x, b.y);
        for (const auto& m : plan_->markers) grow(m.at.x, m.at.y);
        if (register_)
            for (const auto& m : register_->marks) grow(m.position.x(), m.position.y());
    }
    if (!any) return std::nullopt;
    return std::pair{lo, hi};
}

std::optional<FloorPlanView::Fit> FloorPlanView::fitInto(const QRectF& room) const {
    const auto box = worldBox();
    if (!box) return std::nullopt;
    const auto [lo, hi] = *box;
    const double w = std::max(hi.x() - lo.x(), 1e-3), h = std::max(hi.y() - lo.y(), 1e-3);
    Fit f;
    f.scale = std::max(1e-6, std::min(std::max(1.0, room.width()) / w, std::max(1.0, room.height()) / h));
    f.x0 = lo.x();
    f.y0 = lo.y();
    // Centred in the room.
    f.left = room.left() + (room.width() - w * f.scale) / 2;
    f.bottom = room.bottom() - (room.height() - h * f.scale) / 2;
    return f;
}

QRectF FloorPlanView::markerRectAt(const Fit& f, int number) const {
    const auto* m = plan_ ? plan_->marker(number) : nullptr;
    if (!m) return {};
    const QPointF c = f(m->at.x, m->at.y);
    QFont number_font = font();
    number_font.setBold(true);
    number_font.setPointSizeF(std::max(7.0, font().pointSizeF() * 0.85));
    const QFontMetricsF fm(number_font);
    const double ring = kMarkerRadius + 6;  // the outline a register state adds
    const QRectF icon(c.x() - ring, c.y() - ring, 2 * ring, 2 * ring);
    const QRectF tag(c.x() + kMarkerRadius * 0.6, c.y() - kMarkerRadius * 1.9,
                     fm.horizontalAdvance(QString::number(m->number)) + 8, fm.height() + 2);
    return icon.united(tag);
}

std::vector<QRectF> FloorPlanView::obstacles(const Fit& f) const {
    std::vector<QRectF> out;
    if (live_mode_) {
        if (live_robot_) {
            const QPointF c = f(live_robot_->x, live_robot_->y);
            out.emplace_back(c.x() - 16, c.y() - 16, 32, 32);
        }
        return out;
    }
    if (plan_)
        for (const auto& m : plan_->markers) out.push_back(markerRectAt(f, m.number));
    if (register_)
        for (std::size_t i = 0; i < register_->marks.size(); ++i) {
            if (register_numbers_[i] > 0) continue;
            const QPointF c = f(register_->marks[i].position.x(), register_->marks[i].position.y());
            out.emplace_back(c.x() - kMarkerRadius - 6, c.y() - kMarkerRadius - 6, 2 * kMarkerRadius + 12,
                             2 * kMarkerRadius + 12);
        }
    return out;
}

std::optional<QRectF> FloorPlanView::freeCorner(const Fit& whole, QSizeF ls) const {
    // Top left, bottom right, top right (under the north arrow), bottom left (over the scale bar).
    const double w = width(), h = height();
    const QRectF corners[] = {
        {QPointF(8, 8), ls},
        {QPointF(w - 8 - ls.width(), h - 8 - ls.height()), ls},
        {QPointF(w - 8 - ls.width(), kNorthBlock), ls},
        {QPointF(8, h - kMargin - 4 - ls.height()), ls},
    };
    const auto covered = obstacles(whole);
    for (const QRectF& c : corners) {
        if (c.top() < 0 || c.left() < 0 || c.bottom() > h || c.right() > w) continue;
        const bool hits = std::any_of(covered.begin(), covered.end(),
                                      [&](const QRectF& r) { return r.adjusted(-2, -2, 2, 2).intersects(c); });
        if (!hits) return c;
    }
    return std::nullopt;
}

std::optional<FloorPlanView::Layout> FloorPlanView::layout() const {
    const QRectF room = QRectF(rect()).adjusted(kMargin, kMargin, -kMargin, -kMargin);
    const auto whole = fitInto(room);
    if (!whole) return std::nullopt;
    // Open unless folded; left to itself, folded when no corner has room for it open.
    bool folded = fold_ == Fold::Folded;
    QSizeF ls = legendSize(folded);
    if (ls.isEmpty()) return Layout{*whole, {}, folded};
    if (const auto c = freeCorner(*whole, ls)) return Layout{*whole, *c, folded};
    if (fold_ == Fold::Auto) {
        folded = true;
        ls = legendSize(true);
        if (const auto c = freeCorner(*whole, ls)) return Layout{*whole, *c, folded};
    }
    // No free corner: the plan beside the legend, or under it, whichever draws it larger
    // (a margin's width between them: a marker at the plan's edge keeps its ring and number).
    const QRectF beside = room.adjusted(8 + ls.width(), 0, 0, 0);
    const QRectF under = room.adjusted(0, 8 + ls.height(), 0, 0);
    const auto fb = fitInto(beside), fu = fitInto(under);
    const QRectF box(QPointF(8, 8), ls);
    if (fb && (!fu || fb->scale >= fu->scale)) return Layout{*fb, box, folded};
    if (fu) return Layout{*fu, box, folded};
    return Layout{*whole, box, folded};
}

std::optional<QPointF> FloorPlanView::toWidget(QPointF map_xy) const {
    const auto l = layout();
    if (!l) return std::nullopt;
    return l->fit(map_xy.x(), map_xy.y());
}

std::optional<QPointF> FloorPlanView::markerPosition(int number) const {
    const auto l = layout();
    const auto* m = plan_ && !live_mode_ ? plan_->marker(number) : nullptr;
    if (!l || !m) return std::nullopt;
    return l->fit(m->at.x, m->at.y);
}

std::optional<QRectF> FloorPlanView::markerRect(int number) const {
    const auto l = layout();
    if (!l || live_mode_ || !plan_ || !plan_->marker(number)) return std::nullopt;
    return markerRectAt(l->fit, number);
}

std::vector<QPointF> FloorPlanView::rememberedPositions() const {
    std::vector<QPointF> out;
    const auto l = layout();
    if (!l || live_mode_ || !register_) return out;
    for (std::size_t i = 0; i < register_->marks.size(); ++i)
        if (register_numbers_[i] == 0) out.push_back(l->fit(register_->marks[i].position.x(), register_->marks[i].position.y()));
    return out;
}

QRectF FloorPlanView::legendRect() const {
    const auto l = layout();
    return l ? l->legend : QRectF();
}

// ---- legend ----

std::vector<FloorPlanView::LegendLine> FloorPlanView::legendLines(bool folded) const {
    if (!live_mode_ && (!plan_ || plan_->markers.empty())) return {};
    std::vector<LegendLine> lines;
    lines.push_back({kHeader, 0, (folded ? QStringLiteral("▸ ") : QStringLiteral("▾ ")) + tr("Legend")});
    if (folded) return lines;
    if (live_mode_) {
        lines.push_back({kRobotLine, 0, tr("Robot")});
        lines.push_back({kPlannedLine, 0, tr("Planned path")});
        lines.push_back({kWalkedLine, 0, tr("Path walked")});
        return lines;
    }
    std::set<int> categories;  // -1: none named
    for (const auto& m : plan_->markers) categories.insert(m.category ? static_cast<int>(*m.category) : -1);
    if (register_)
        for (const auto& m : register_->marks) categories.insert(m.category ? static_cast<int>(*m.category) : -1);
    for (int c : categories) lines.push_back({kCategory, c, hazardCategoryTitle(categoryOf(c))});
    if (register_) {
        std::set<int> states;
        for (const auto& m : register_->marks) states.insert(static_cast<int>(m.state));
        for (int s : states) lines.push_back({kState, s, hazardStateTitle(static_cast<HazardState>(s))});
    }
    return lines;
}

QSizeF FloorPlanView::legendSize(bool folded) const {
    const auto lines = legendLines(folded);
    if (lines.empty()) return {};
    const QFontMetricsF fm(font());
    const double line = std::max<double>(fm.height(), 2 * kLegendIcon + 6);
    double text_w = 0;
    for (const auto& l : lines) text_w = std::max(text_w, fm.horizontalAdvance(l.text));
    return {text_w + 4 + 2 * kLegendIcon + 10 + 8, line * static_cast<double>(lines.size()) + 8};
}

void FloorPlanView::paintLegend(QPainter& p, const QRectF& box, bool folded) {
    const auto lines = legendLines(folded);
    if (lines.empty() || box.isEmpty()) return;
    p.setFont(font());
    const double line = (box.height() - 8) / static_cast<double>(lines.size());
    p.setPen(QPen(QColor(180, 180, 175), 1.0));
    p.setBrush(QColor(255, 255, 255, 235));
    p.drawRoundedRect(box, 4, 4);
    double y = box.top() + 4;
    const double text_x = box.left() + 4 + 2 * kLegendIcon + 10;
    for (const auto& l : lines) {
        const QPointF sample(box.left() + 6 + kLegendIcon, y + line / 2);
        switch (l.kind) {
            case kHeader: break;
            case kCategory:
                paintHazardIcon(p, sample, kLegendIcon, categoryOf(l.value), register_ ? kNeutralIcon : kFindingRed);
                break;
            case kState:
                paintHazardStateMark(p, sample, kLegendIcon - 1.5, core::HazardCategory::Other,
                                     static_cast<HazardState>(l.value));
                break;
            case kRobotLine: paintRobot(p, sample, 0.0, kLegendIcon); break;
            case kPlannedLine:
                p.setPen(plannedPen(3.0));
                p.drawLine(sample + QPointF(-kLegendIcon, 0), sample + QPointF(kLegendIcon, 0));
                break;
            case kWalkedLine:
                p.setPen(QPen(kWalked, 3.0));
                p.drawLine(sample + QPointF(-kLegendIcon, 0), sample + QPointF(kLegendIcon, 0));
                break;
        }
        QFont f = font();
        f.setBold(l.kind == kHeader);
        p.setFont(f);
        p.setPen(QColor(30, 30, 30));
        const double x = l.kind == kHeader ? box.left() + 6 : text_x;
        p.drawText(QRectF(x, y, box.right() - x - 2, line), Qt::AlignVCenter | Qt::AlignLeft, l.text);
        y += line;
    }
    p.setFont(font());
}

// ---- painting ----

void FloorPlanView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), QColor(250, 250, 247));
    const auto l = layout();
    if (!l) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        QString text = tr("Open an inspection to see its floor plan.");
        if (live_mode_) text = tr("Waiting for the map: it is drawn here as the robot walks.");
        else if (plan_) text = tr("No frame of this inspection has a position, so there is no plan to draw.");
        p.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap, text);
        return;
    }
    if (live_mode_)
        paintLive(p, l->fit);
    else
        paintPlan(p, l->fit);
    paintLegend(p, l->legend, l->folded);
    paintScaleAndNorth(p, l->fit);
}

void FloorPlanView::paintLive(QPainter& p, const Fit& f) {
    if (!live_image_.isNull()) {
        // Cell-sharp: the image is the costmap's cells, scaled without smoothing (cheap).
        p.setRenderHint(QPainter::SmoothPixmapTransform, false);
        const QRectF target(f(live_world_.left(), live_world_.bottom()), f(live_world_.right(), live_world_.top()));
        p.drawImage(target, live_image_);
    }
    auto polyline = [&](const std::vector<Eigen::Vector3d>& pts) {
        QPolygonF line;
        line.reserve(static_cast<int>(pts.size()));
        for (const auto& pt : pts) line << f(pt.x(), pt.y());
        p.drawPolyline(line);
    };
    p.setBrush(Qt::NoBrush);
    if (live_walked_.size() >= 2) {
        p.setPen(QPen(kWalked, 2.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        polyline(live_walked_);
    }
    if (live_planned_.size() >= 2) {
        p.setPen(plannedPen(2.5));
        polyline(live_planned_);
        p.setPen(QPen(Qt::white, 1.5));
        p.setBrush(kPlanned);
        p.drawEllipse(f(live_planned_.back().x(), live_planned_.back().y()), 5, 5);
    }
    if (live_robot_) paintRobot(p, f(live_robot_->x, live_robot_->y), live_robot_->yaw, 10);
}

void FloorPlanView::paintPlan(QPainter& p, const Fit& f) {
    const auto& fp = *plan_;
    // Walls and fixed objects: the grid's occupied cells, merged into rectangles.
    if (fp.grid) {
        const auto& g = *fp.grid;
        // The mapped floor: a quiet tone, so walls and hazards stand out on it.
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(232, 230, 224));
        p.drawRect(QRectF(f(g.origin_x, g.origin_y + g.height * g.resolution),
                          f(g.origin_x + g.width * g.resolution, g.origin_y)));
        p.setBrush(QColor(70, 72, 76));
        for (const auto& r : fp.walls) {
            const QPointF a = f(g.origin_x + r.x * g.resolution, g.origin_y + (r.y + r.h) * g.resolution);
            const QPointF b = f(g.origin_x + (r.x + r.w) * g.resolution, g.origin_y + r.y * g.resolution);
            p.drawRect(QRectF(a, b));
        }
    }
    // The path walked.
    const auto& path = fp.plan.trajectory();
    if (path.size() >= 2) {
        QPainterPath line(f(path.front().x, path.front().y));
        for (const auto& pt : path) line.lineTo(f(pt.x, pt.y));
        p.setBrush(Qt::NoBrush);
        p.setPen(QPen(kWalked, 2.0));
        p.drawPath(line);
        p.setBrush(kWalked);
        p.drawEllipse(f(path.front().x, path.front().y), 4, 4);
    }
    // The selected frame's place: a yellow ring with a cross, under the markers.
    if (selected_place_) {
        const QPointF c = f(selected_place_->x(), selected_place_->y());
        p.setPen(QPen(QColor(20, 20, 20), 5.0));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(c, kMarkerRadius + 8, kMarkerRadius + 8);
        p.setPen(QPen(QColor(255, 200, 0), 3.0));
        p.drawEllipse(c, kMarkerRadius + 8, kMarkerRadius + 8);
        p.drawLine(c + QPointF(-kMarkerRadius - 14, 0), c + QPointF(-kMarkerRadius - 4, 0));
        p.drawLine(c + QPointF(kMarkerRadius + 4, 0), c + QPointF(kMarkerRadius + 14, 0));
        p.drawLine(c + QPointF(0, -kMarkerRadius - 14), c + QPointF(0, -kMarkerRadius - 4));
        p.drawLine(c + QPointF(0, kMarkerRadius + 4), c + QPointF(0, kMarkerRadius + 14));
    }
    // The register's hazards this visit's findings did not see: hollow, where they were.
    if (register_)
        for (std::size_t i = 0; i < register_->marks.size(); ++i)
            if (register_numbers_[i] == 0) {
                const auto& m = register_->marks[i];
                paintHazardStateMark(p, f(m.position.x(), m.position.y()), kMarkerRadius, m.category, m.state);
            }
    // The findings: a ring for the place's uncertainty, the category's icon at the place
    // (coloured by the register state when there is one, else red, grey for a false alarm),
    // outlined in red dots where only the robot's position is known, and the number beside it.
    QFont number_font = font();
    number_font.setBold(true);
    number_font.setPointSizeF(std::max(7.0, font().pointSizeF() * 0.85));
    for (const auto& m : fp.markers) {
        const QPointF c = f(m.at.x, m.at.y);
        const auto state = markerState(m.number);
        const QColor colour = state ? hazardStateColour(*state)
                              : m.false_alarm ? QColor(120, 120, 120)
                                              : kFindingRed;
        if (m.radius_m > 0) {
            p.setPen(QPen(colour, 1.0, Qt::DashLine));
            p.setBrush(Qt::NoBrush);
            const double r = m.radius_m * f.scale;
            p.drawEllipse(c, r, r);
        }
        if (m.number == selected_number_) {
            p.setPen(QPen(QColor(255, 200, 0), 4.0));
            p.setBrush(Qt::NoBrush);
            p.drawEllipse(c, kMarkerRadius + 7, kMarkerRadius + 7);
        }
        if (state)
            paintHazardStateMark(p, c, kMarkerRadius, m.category, *state);
        else
            paintHazardIcon(p, c, kMarkerRadius, m.category, colour);
        if (!m.placed) {
            p.setPen(QPen(colour, 2.0, Qt::DotLine));
            p.setBrush(Qt::NoBrush);
            p.drawEllipse(c, kMarkerRadius + 2, kMarkerRadius + 2);
        }
        p.setFont(number_font);
        const QString label = QString::number(m.number);
        const QRectF tag(c.x() + kMarkerRadius * 0.6, c.y() - kMarkerRadius * 1.9,
                         p.fontMetrics().horizontalAdvance(label) + 8, p.fontMetrics().height() + 2);
        p.setPen(QPen(colour, 1.0));
        p.setBrush(Qt::white);
        p.drawRoundedRect(tag, 3, 3);
        p.setPen(colour.darker(120));
        p.drawText(tag, Qt::AlignCenter, label);
    }
}

void FloorPlanView::paintScaleAndNorth(QPainter& p, const Fit& f) {
    // A scale bar (a round length near a fifth of the width) and the map's "up".
    const double want_m = (width() - 2 * kMargin) / 5.0 / f.scale;
    const double k = std::pow(10.0, std::floor(std::log10(std::max(want_m, 1e-6))));
    const double bar_m = want_m / k >= 5 ? 5 * k : want_m / k >= 2 ? 2 * k : k;
    const double bar_px = bar_m * f.scale;
    const QPointF s0(kMargin, height() - kMargin / 2);
    p.setFont(font());
    p.setPen(QPen(QColor(40, 40, 40), 2.0));
    p.drawLine(s0, s0 + QPointF(bar_px, 0));
    p.drawLine(s0 + QPointF(0, -4), s0 + QPointF(0, 4));
    p.drawLine(s0 + QPointF(bar_px, -4), s0 + QPointF(bar_px, 4));
    p.drawText(QPointF(s0.x() + bar_px + 6, s0.y() + 4), tr("%1 m").arg(bar_m, 0, 'g', 3));
    // North: the map's +y (SLAM's map has no compass; the plan treats +y as its north).
    const QPointF tip(width() - kMargin, 10);
    const double arrow_h = 26;
    QPolygonF left{{tip, tip + QPointF(-8, arrow_h), tip + QPointF(0, arrow_h - 7)}};
    QPolygonF right{{tip, tip + QPointF(8, arrow_h), tip + QPointF(0, arrow_h - 7)}};
    p.setPen(QPen(QColor(40, 40, 40), 1.2));
    p.setBrush(QColor(40, 40, 40));
    p.drawPolygon(left);
    p.setBrush(Qt::white);
    p.drawPolygon(right);
    QFont north = font();
    north.setBold(true);
    p.setFont(north);
    p.setPen(QColor(40, 40, 40));
    p.drawText(QRectF(tip.x() - 40, tip.y() + arrow_h + 1, 80, p.fontMetrics().height()),
               Qt::AlignHCenter | Qt::AlignTop, tr("N", "north arrow"));
    p.setFont(font());
    const QString plus_y = tr("map +y");
    const double plus_w = p.fontMetrics().horizontalAdvance(plus_y) + 4;
    p.drawText(QRectF(std::min(tip.x() - plus_w / 2, width() - 4 - plus_w), tip.y() + arrow_h + 1 + p.fontMetrics().height(),
                      plus_w, p.fontMetrics().height()),
               Qt::AlignHCenter | Qt::AlignTop, plus_y);
}

void FloorPlanView::mousePressEvent(QMouseEvent* event) {
    const QPointF at = event->position();
    // The legend's title folds and unfolds it.
    if (const auto l = layout(); l && !l->legend.isEmpty()) {
        const QFontMetricsF fm(font());
        const double line = std::max<double>(fm.height(), 2 * kLegendIcon + 6);
        if (QRectF(l->legend.topLeft(), QSizeF(l->legend.width(), line + 4)).contains(at)) {
            setLegendCollapsed(!l->folded);
            return;
        }
    }
    if (!plan_ || live_mode_) return;
    int best = 0;
    double best_d = kMarkerRadius + 4;
    const auto l = layout();
    if (!l) return;
    for (const auto& m : plan_->markers) {
        const QPointF c = l->fit(m.at.x, m.at.y);
        const double d = std::hypot(c.x() - at.x(), c.y() - at.y());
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
