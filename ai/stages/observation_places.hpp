#pragma once
// Where each unsafe frame's hazard is on the map: the report stage casts B3's box through the
// inspection's camera (its settings' "camera": size, field of view, mount) from the frame's
// pose onto the inspection's LiDAR map (its OctoMap file) or the floor, and stores the place
// with the assessment (core::slam::placeOnMap). Runs on the thread that owns the store.
#include <string>

#include "core/store/inspection_store.hpp"

namespace sitewalk::ai::stages {

struct PlacementSummary {
    int placed = 0;        // on the map or the floor
    int bearing_only = 0;  // the ray met nothing: only the direction is known
    int no_box = 0;        // unsafe, but B3 gave no box
    int no_pose = 0;       // unsafe with a box, but the frame has no pose (a video)
    bool used_map = false; // the inspection's OctoMap was read
    std::string note;      // why nothing could be placed, in words ("" when something was)
};

// Places every latest unsafe (or held) assessment that has a box and a posed frame.
PlacementSummary placeObservations(core::InspectionStore& store);

}  // namespace sitewalk::ai::stages
