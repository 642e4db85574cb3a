#pragma once
// A keyframe: a sweep kept for loop closure and for building maps, anchored to a pose-graph
// node. Its cloud is in the sensor frame, deskewed and thinned.
#include "core/slam/preprocessing.hpp"
#include "core/types/pose.hpp"
#include "core/types/time.hpp"

namespace sitewalk::core::slam {

struct Keyframe {
    int id = 0;                        // == pose-graph node
    Timestamp stamp;
    Pose3 odom_pose = Pose3::Identity();  // sensor, odometry frame, when it was taken
    double path_length = 0;            // m travelled since the start, at this keyframe
    Points cloud;                      // sensor frame
};

}  // namespace sitewalk::core::slam
