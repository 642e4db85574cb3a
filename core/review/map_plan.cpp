#include "core/review/map_plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sitewalk::core::review {

MapPlan::MapPlan(const std::vector<FrameRecord>& frames, double margin_m) {
    double lo_x = std::numeric_limits<double>::max(), lo_y = lo_x;
    double hi_x = std::numeric_limits<double>::lowest(), hi_y = hi_x;
    for (const auto& f : frames) {
        if (!f.pose) continue;
        const PlanPoint p{f.pose->translation().x(), f.pose->translation().y()};
        // A pose from someone else's file can hold anything; past 2^53 m the grid step would
        // not even move a coordinate.
        if (!(std::abs(p.x) <= kMaxCoordinateM && std::abs(p.y) <= kMaxCoordinateM)) {
            ++left_off_;
            continue;
        }
        trajectory_.push_back(p);
        positions_[f.id] = p;
        lo_x = std::min(lo_x, p.x);
        lo_y = std::min(lo_y, p.y);
        hi_x = std::max(hi_x, p.x);
        hi_y = std::max(hi_y, p.y);
    }
    if (trajectory_.empty()) return;
    min_ = {lo_x - margin_m, lo_y - margin_m};
    max_ = {hi_x + margin_m, hi_y + margin_m};
}

std::optional<PlanPoint> MapPlan::framePosition(Id frame_id) const {
    auto it = positions_.find(frame_id);
    if (it == positions_.end()) return std::nullopt;
    return it->second;
}

double MapPlan::scale(const PlanBox& box) const {
    const double w = std::max(max_.x - min_.x, 1e-6), h = std::max(max_.y - min_.y, 1e-6);
    return std::min(box.width / w, box.height / h);
}

PlanPoint MapPlan::toBox(PlanPoint world, const PlanBox& box) const {
    const double s = scale(box);
    const double used_w = (max_.x - min_.x) * s, used_h = (max_.y - min_.y) * s;
    const double ox = box.x + (box.width - used_w) / 2, oy = box.y + (box.height - used_h) / 2;
    const double px = ox + (world.x - min_.x) * s;
    const double py = box.y_down ? oy + used_h - (world.y - min_.y) * s : oy + (world.y - min_.y) * s;
    return {px, py};
}

void MapPlan::extend(PlanPoint lo, PlanPoint hi) {
    if (empty()) return;
    const auto ok = [](PlanPoint p) { return std::abs(p.x) <= kMaxCoordinateM && std::abs(p.y) <= kMaxCoordinateM; };
    if (!ok(lo) || !ok(hi)) return;
    min_ = {std::min(min_.x, lo.x), std::min(min_.y, lo.y)};
    max_ = {std::max(max_.x, hi.x), std::max(max_.y, hi.y)};
}

MapPlan MapPlan::zoomed(PlanPoint centre, double half_m) const {
    MapPlan z = *this;
    const auto fit = [half_m](double c, double lo, double hi) {
        if (hi - lo <= 2 * half_m) return std::pair{lo, hi};
        const double a = std::clamp(c - half_m, lo, hi - 2 * half_m);
        return std::pair{a, a + 2 * half_m};
    };
    const auto [x0, x1] = fit(centre.x, min_.x, max_.x);
    const auto [y0, y1] = fit(centre.y, min_.y, max_.y);
    z.min_ = {x0, y0};
    z.max_ = {x1, y1};
    return z;
}

double MapPlan::metresToBox(double metres, const PlanBox& box) const { return metres * scale(box); }

std::string MapPlan::leftOffNote() const {
    if (left_off_ == 0) return {};
    return (left_off_ == 1 ? std::string("1 frame has a position")
                           : std::to_string(left_off_) + " frames have a position") +
           " more than 10000 km from the map origin, or not a number, and " +
           (left_off_ == 1 ? "is" : "are") + " left off the map.";
}

double MapPlan::gridStep() const {
    const double extent = std::max(max_.x - min_.x, max_.y - min_.y);
    double step = 1;
    // Every coordinate is within kMaxCoordinateM, so the extent is below 1e8 m.
    for (double decade = 1; decade < 1e9; decade *= 10) {
        for (double m : {1.0, 2.0, 5.0}) {
            step = m * decade;
            if (extent / step <= 10) return step;
        }
    }
    return step;
}

std::vector<double> MapPlan::gridLines(bool x_axis) const {
    std::vector<double> lines;
    if (empty()) return lines;
    const double step = gridStep();
    const double lo = x_axis ? min_.x : min_.y, hi = x_axis ? max_.x : max_.y;
    // Counted in whole steps, so that the count is known before the first line is drawn.
    const auto first = static_cast<long long>(std::ceil(lo / step));
    const auto last = static_cast<long long>(std::floor(hi / step));
    for (long long k = first; k <= last && lines.size() < static_cast<std::size_t>(kMaxGridLines); ++k)
        lines.push_back(static_cast<double>(k) * step);
    return lines;
}

}  // namespace sitewalk::core::review
