#pragma once
// Colours for the LiDAR map's points from the camera frames the inspection keeps: each point
// is projected, with the inspection's camera model (its settings' "camera") and each posed
// frame's pose, into the frames that see it, and takes the pixel of the nearest one (the
// closest view, the least blur and the least chance that something stands in between; no
// occlusion test beyond that). Used by the LAS export (map_export.hpp). Any thread.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/slam/las_writer.hpp"
#include "core/store/inspection_store.hpp"

namespace sitewalk::core::review {

struct MapColourOptions {
    std::size_t max_frames = 120;   // a longer walk's frames are taken evenly, so the cost stays bounded
    double max_range_m = 12;        // farther than this a pixel covers too much to colour a point
};

// One colour per point (16 bits a channel, as LAS stores them), black for the points no frame
// saw; empty when the inspection has no camera model or no posed frame saw any point.
std::vector<slam::LasColour> mapColours(const InspectionStore& store, const std::vector<Eigen::Vector3f>& points,
                                        const MapColourOptions& options = {}, std::size_t* coloured = nullptr);

}  // namespace sitewalk::core::review
