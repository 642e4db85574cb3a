#include "app/gui/saved_map.hpp"

#include <QCoreApplication>
#include <system_error>

#include "core/slam/map_io.hpp"
#include "core/store/inspection_store.hpp"

namespace sitewalk::gui {
namespace fs = std::filesystem;
namespace {

fs::path firstExisting(const fs::path& dir, const char* name) {
    std::error_code ec;
    for (const fs::path& p : {dir / "maps" / name, dir / name})
        if (fs::is_regular_file(p, ec)) return p;
    // maps/<session>/map.pcd, as SlamSystem::saveMap(dir / "maps" / <name>) leaves it.
    if (fs::is_directory(dir / "maps", ec))
        for (const auto& entry : fs::directory_iterator(dir / "maps", ec))
            if (entry.is_directory(ec) && fs::is_regular_file(entry.path() / name, ec)) return entry.path() / name;
    return {};
}

SavedMap load(const fs::path& pcd, const fs::path& bt, std::size_t max_points, std::size_t max_voxels) {
    SavedMap m;
    m.pcd = pcd;
    m.bt = bt;
    if (!pcd.empty()) {
        std::vector<Eigen::Vector3f> points;
        std::string error;
        if (core::slam::readPcd(pcd, points, &error)) {
            if (max_points > 0 && points.size() > max_points) {
                const double step = static_cast<double>(points.size()) / static_cast<double>(max_points);
                std::vector<Eigen::Vector3f> thinned;
                thinned.reserve(max_points);
                for (std::size_t i = 0; i < max_points; ++i)
                    thinned.push_back(points[static_cast<std::size_t>(static_cast<double>(i) * step)]);
                points = std::move(thinned);
            }
            m.points = std::make_shared<const std::vector<Eigen::Vector3f>>(std::move(points));
        } else {
            m.note = QCoreApplication::translate("sitewalk::gui::SavedMap",
                                                 "The saved map %1 cannot be read (%2); the findings are shown "
                                                 "without it.")
                         .arg(QString::fromStdString(pcd.filename().string()), QString::fromStdString(error));
        }
    }
    if (!bt.empty()) {
        QString error;
        m.voxels = readOctoMapVoxels(bt, max_voxels, &error);
        if (!m.voxels && m.note.isEmpty()) m.note = error;
    }
    return m;
}

}  // namespace

SavedMap loadSavedMap(const fs::path& dir, std::size_t max_points, std::size_t max_voxels) {
    return load(firstExisting(dir, "map.pcd"), firstExisting(dir, "map.bt"), max_points, max_voxels);
}

SavedMap loadSavedMap(const core::InspectionStore& store, std::size_t max_points, std::size_t max_voxels) {
    // The newest recorded file of each kind wins; files found by name are the fallback.
    fs::path pcd = store.latestMapFile(core::MapFileKind::PointsPcd);
    fs::path bt = store.latestMapFile(core::MapFileKind::OctomapBt);
    if (pcd.empty()) pcd = firstExisting(store.dir(), "map.pcd");
    if (bt.empty()) bt = firstExisting(store.dir(), "map.bt");
    return load(pcd, bt, max_points, max_voxels);
}

}  // namespace sitewalk::gui
