#pragma once
// A 2D plan of the walk from the frame poses: the trajectory, where each frame was
// taken, and a transform into a drawing box (PDF points or SVG pixels). Pure geometry.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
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
    // A position farther than this from the map origin (10 000 km), or not a number, is no
    // place on a site: such a frame is left off the plan (and counted in leftOff()).
    static constexpr double kMaxCoordinateM = 1e7;
    // Grid lines drawn per axis at most, whatever the extent.
    static constexpr int kMaxGridLines = 24;

    explicit MapPlan(const std::vector<FrameRecord>& frames, double margin_m = 1.0);

    bool empty() const { return trajectory_.empty(); }
    const std::vector<PlanPoint>& trajectory() const { return trajectory_; }  // metres
    std::optional<PlanPoint> framePosition(Id frame_id) const;
    // Frames whose pose was left off the plan (see kMaxCoordinateM).
    std::size_t leftOff() const { return left_off_; }
    // The report's sentence about leftOff() frames; empty when there are none.
    std::string leftOffNote() const;
    // Maps a point in metres into `box`, same scale on both axes, centred.
    PlanPoint toBox(PlanPoint world, const PlanBox& box) const;
    double metresToBox(double metres, const PlanBox& box) const;
    // A round grid spacing (1, 2, 5 x 10^k m) that gives at most about ten lines.
    double gridStep() const;
    // Where the grid lines cross the x (or y) axis inside the plan, in metres: whole multiples
    // of gridStep(), at most kMaxGridLines.
    std::vector<double> gridLines(bool x_axis) const;
    PlanPoint minCorner() const { return min_; }
    PlanPoint maxCorner() const { return max_; }
    // Grows the plan to hold [lo, hi] too (the walls SLAM mapped, the hazards' places), within
    // kMaxCoordinateM; nothing when the plan is empty (no pose: nowhere to draw the walk).
    void extend(PlanPoint lo, PlanPoint hi);
    // The same plan seen through a window of `half_m` metres each side of `centre`, kept inside
    // the plan where it is larger than the window.
    MapPlan zoomed(PlanPoint centre, double half_m) const;

private:
    double scale(const PlanBox& box) const;

    std::vector<PlanPoint> trajectory_;
    std::map<Id, PlanPoint> positions_;
    PlanPoint min_, max_;
    std::size_t left_off_ = 0;
};

}  // namespace sitewalk::core::review
