#pragma once
// The inspection's maps in the formats survey, BIM and robotics tools open: the LiDAR map's
// points as PCD or PLY (PCL's I/O) or LAS 1.4 (core/slam/las_writer.hpp), and SLAM's floor
// plan as a ROS map (Nav2 map_server's .yaml + .pgm) or a PNG with its world file (.pgw) for
// GIS and CAD. Opens its own read-only store, so it may run on any thread.
#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

namespace sitewalk::core::review {

enum class MapFormat { Pcd, Ply, Las, RosMap, Png };

// "pcd" | "ply" | "las" | "rosmap" (or "yaml", "pgm": its files' extensions) | "png"; nullopt
// for anything else.
std::optional<MapFormat> parseMapFormat(std::string_view name);
const char* mapFormatName(MapFormat f);  // "pcd", "ply", "las", "rosmap", "png"

// Whether the inspection in `inspection_dir` has the map `format` is made of: the saved LiDAR
// map for las/ply/pcd, the floor plan for rosmap/png. Throws StoreError.
bool hasMapFor(const std::filesystem::path& inspection_dir, MapFormat format);
// True for the formats of the LiDAR points (pcd, ply, las), false for the floor plan's.
bool isPointFormat(MapFormat format);

// Writes the newest saved map of the inspection in `inspection_dir` to `out` and returns
// every file written: `out` itself; for a ROS map the .yaml and the .pgm beside it (`out`
// may name either); for a PNG also its .pgw world file. Each file is written whole or not
// at all. Throws StoreError, or ExportError saying what is missing.
std::vector<std::filesystem::path> exportMap(const std::filesystem::path& inspection_dir, MapFormat format,
                                             const std::filesystem::path& out);

}  // namespace sitewalk::core::review
