#pragma once
// A planned path in the map frame: points from start to goal, roughly evenly spaced.
#include <Eigen/Core>
#include <vector>

namespace sitewalk::core::nav {

struct Path {
    std::vector<Eigen::Vector2d> points;

    bool empty() const { return points.empty(); }
    std::size_t size() const { return points.size(); }
    double length() const {
        double l = 0;
        for (std::size_t i = 1; i < points.size(); ++i) l += (points[i] - points[i - 1]).norm();
        return l;
    }
};

}  // namespace sitewalk::core::nav
