#pragma once
// A 2D plan of the walk from the frame poses: the trajectory, where each frame was
// taken, and a transform into a drawing box (PDF points or SVG pixels). Pure geometry.
#include <map>
#include <optional>
#include <vector>

#include "core/store/records.hpp"

namespace sitewalk::core::review {

struct PlanPoint {
    double x = 0, y = 0;
};

// A drawing box; y_down for SVG-like targets, y up for PDF.
struct PlanBox {
    double x = 0, y = 0, width = 0, height = 0;
    bool y_down = false;
};

class MapPlan {
public:
    explicit MapPlan(const std::vector<FrameRecord>& frames, double margin_m = 1.0);

    bool empty() const { return trajectory_.empty(); }
    const std::vector<PlanPoint>& trajectory() const { return trajectory_; }  // metres
    std::optional<PlanPoint> framePosition(Id frame_id) const;
    // Maps a point in metres into `box`, same scale on both axes, centred.
    PlanPoint toBox(PlanPoint world, const PlanBox& box) const;
    double metresToBox(double metres, const PlanBox& box) const;
    // A round grid spacing (1, 2, 5 x 10^k m) that gives at most about ten lines.
    double gridStep() const;
    PlanPoint minCorner() const { return min_; }
    PlanPoint maxCorner() const { return max_; }

private:
    double scale(const PlanBox& box) const;

    std::vector<PlanPoint> trajectory_;
    std::map<Id, PlanPoint> positions_;
    PlanPoint min_, max_;
};

}  // namespace sitewalk::core::review
