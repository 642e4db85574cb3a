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

double MapPlan::metresToBox(double metres, const PlanBox& box) const { return metres * scale(box); }

double MapPlan::gridStep() const {
    const double extent = std::max(max_.x - min_.x, max_.y - min_.y);
    double step = 1;
    for (double decade = 1; decade < 1e6; decade *= 10) {
        for (double m : {1.0, 2.0, 5.0}) {
            step = m * decade;
            if (extent / step <= 10) return step;
        }
    }
    return step;
}

}  // namespace sitewalk::core::review
