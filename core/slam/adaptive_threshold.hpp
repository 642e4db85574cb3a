#pragma once
// How far off the motion prediction usually is, learnt online: sets ICP's correspondence
// distance so it is wide after surprises and tight when the motion is smooth.
#include "core/types/pose.hpp"

namespace sitewalk::core::slam {

struct ThresholdConfig {
    double initial = 1.0;      // m, until enough motion has been seen
    double min_motion = 0.05;  // m: smaller steps tell nothing about the model error
    double lever = 10.0;       // m: typical range, turns a rotation error into a displacement
    double floor = 0.2;        // m: never tighter: a tighter kernel (sigma / 3) lets far walls
                               // fall out as outliers after a little drift, and yaw then slides
};

class AdaptiveThreshold {
public:
    explicit AdaptiveThreshold(const ThresholdConfig& config = {}) : config_(config) {}

    // `deviation` = prediction^-1 * estimate, `motion` = the step the sensor made.
    void update(const Pose3& deviation, const Pose3& motion);
    // Standard deviation of the model error (m).
    double sigma() const;
    void reset() { sum2_ = 0, samples_ = 0; }

private:
    ThresholdConfig config_;
    double sum2_ = 0;
    int samples_ = 0;
};

}  // namespace sitewalk::core::slam
