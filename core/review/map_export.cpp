#include "core/review/map_export.hpp"

#include <functional>
#include <locale>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "core/review/exporter.hpp"
#include "core/review/floor_grid.hpp"
#include "core/review/map_colours.hpp"
#include "core/slam/las_writer.hpp"
#include "core/slam/map_io.hpp"

namespace sitewalk::core::review {
namespace {

namespace fs = std::filesystem;

std::vector<Eigen::Vector3f> mapPoints(const InspectionStore& store, Timestamp* created) {
    const fs::path pcd = store.latestMapFile(MapFileKind::PointsPcd);
    if (pcd.empty())
        throw ExportError("This inspection has no saved LiDAR map (maps/map.pcd). Run its walk with SLAM, "
                          "or export a report format instead.");
    for (const MapFileRecord& f : store.mapFiles())
        if (f.kind == MapFileKind::PointsPcd) *created = f.created_at;
    std::vector<Eigen::Vector3f> points;
    std::string error;
    if (!slam::readPcd(pcd, points, &error)) throw ExportError(error);
    if (points.empty()) throw ExportError("The inspection's LiDAR map has no points: map the site again.");
    return points;
}

FloorGrid floorGrid(const InspectionStore& store) {
    InspectionSnapshot s;
    s.dir = store.dir();
    s.map_files = store.mapFiles();
    std::string problem;
    auto g = loadFloorGrid(s, &problem);
    if (!g) {
        if (problem.empty())
            throw ExportError("This inspection has no saved floor plan (maps/map.pgm and map.yaml). Run its walk "
                              "with SLAM, or export a report format instead.");
        throw ExportError("The inspection's floor plan cannot be read: " + problem + ".");
    }
    return std::move(*g);
}

slam::OccupancyGrid toOccupancy(const FloorGrid& g) {
    slam::OccupancyGrid o;
    o.resolution = g.resolution;
    o.origin = {g.origin_x, g.origin_y};
    o.width = g.width;
    o.height = g.height;
    o.cells.assign(g.occupied.size(), slam::OccupancyGrid::kUnknown);
    for (std::size_t i = 0; i < o.cells.size(); ++i)
        if (g.occupied[i]) o.cells[i] = slam::OccupancyGrid::kOccupied;
        else if (i < g.free.size() && g.free[i]) o.cells[i] = slam::OccupancyGrid::kFree;
    return o;
}

// A writer that leaves a file at `path` (PCL writes files, not bytes), made whole-or-nothing.
void writeThrough(const fs::path& out, const std::function<bool(const fs::path&, std::string*)>& write) {
    const fs::path tmp = out.string() + ".partial";
    std::string error;
    if (!write(tmp, &error)) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw ExportError(error);
    }
    std::error_code ec;
    fs::rename(tmp, out, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw ExportError("Could not write " + out.string() + ": " + ec.message());
    }
}

// The world file of an image whose upper-left pixel's corner is at (x0, y1): pixel size,
// two rotation terms, minus the pixel size (rows go down), then the upper-left pixel's centre.
std::string worldFile(const FloorGrid& g) {
    std::ostringstream w;
    w.imbue(std::locale::classic());
    w.setf(std::ios::fixed);
    w.precision(10);
    w << g.resolution << "\n0\n0\n" << -g.resolution << "\n" << g.origin_x + g.resolution / 2 << "\n"
      << g.origin_y + g.height * g.resolution - g.resolution / 2 << "\n";
    return w.str();
}

}  // namespace

std::optional<MapFormat> parseMapFormat(std::string_view n) {
    if (n == "pcd") return MapFormat::Pcd;
    if (n == "ply") return MapFormat::Ply;
    if (n == "las") return MapFormat::Las;
    if (n == "rosmap" || n == "yaml" || n == "pgm") return MapFormat::RosMap;
    if (n == "png") return MapFormat::Png;
    return std::nullopt;
}

const char* mapFormatName(MapFormat f) {
    switch (f) {
        case MapFormat::Pcd: return "pcd";
        case MapFormat::Ply: return "ply";
        case MapFormat::Las: return "las";
        case MapFormat::RosMap: return "rosmap";
        case MapFormat::Png: return "png";
    }
    return "";
}

bool isPointFormat(MapFormat f) { return f == MapFormat::Pcd || f == MapFormat::Ply || f == MapFormat::Las; }

bool hasMapFor(const fs::path& dir, MapFormat format) {
    auto store = InspectionStore::open(dir, InspectionStore::Mode::ReadOnly);
    const fs::path file = store->latestMapFile(isPointFormat(format) ? MapFileKind::PointsPcd : MapFileKind::GridPgm);
    std::error_code ec;
    return !file.empty() && fs::is_regular_file(file, ec);
}

std::vector<fs::path> exportMap(const fs::path& dir, MapFormat format, const fs::path& out) {
    auto store = InspectionStore::open(dir, InspectionStore::Mode::ReadOnly);
    Timestamp created;
    switch (format) {
        case MapFormat::Pcd: {
            const auto points = mapPoints(*store, &created);
            writeThrough(out, [&](const fs::path& p, std::string* e) { return slam::writePcd(p, points, e); });
            return {out};
        }
        case MapFormat::Ply: {
            const auto points = mapPoints(*store, &created);
            writeThrough(out, [&](const fs::path& p, std::string* e) { return slam::writePly(p, points, e); });
            return {out};
        }
        case MapFormat::Las: {
            const auto points = mapPoints(*store, &created);
            slam::LasOptions o;
            o.created = created;
            // Point format 7 when the camera frames colour the map, 6 otherwise. The saved map
            // keeps no intensity (SLAM's map is positions only): it stays 0.
            writeFileWhole(out, slam::lasBytes(points, o, {}, mapColours(*store, points)));
            return {out};
        }
        case MapFormat::RosMap: {
            const auto occupancy = toOccupancy(floorGrid(*store));
            fs::path yaml = out, pgm = out;
            if (out.extension() == ".pgm") yaml.replace_extension(".yaml");
            else pgm.replace_extension(".pgm");
            if (yaml == pgm) yaml += ".yaml";
            writeFileWhole(pgm, slam::gridPgmBytes(occupancy));
            writeFileWhole(yaml, slam::gridYamlText(occupancy, pgm.filename().string()));
            return {yaml, pgm};
        }
        case MapFormat::Png: {
            const FloorGrid g = floorGrid(*store);
            const std::string pgm = slam::gridPgmBytes(toOccupancy(g));
            // The PGM's pixels (after its header) are the PNG's: one grey byte a cell, the top row first.
            const cv::Mat image(g.height, g.width, CV_8UC1,
                                const_cast<char*>(pgm.data() + pgm.size() - static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height)));
            std::vector<std::uint8_t> png;
            if (!cv::imencode(".png", image, png)) throw ExportError("Could not encode the floor plan as PNG.");
            fs::path pgw = out;
            pgw.replace_extension(".pgw");
            if (pgw == out) pgw += ".pgw";
            writeFileWhole(out, std::string(png.begin(), png.end()));
            writeFileWhole(pgw, worldFile(g));
            return {out, pgw};
        }
    }
    return {};
}

}  // namespace sitewalk::core::review
