#include "runtime/inspection_map.hpp"

#include <set>

namespace sitewalk::runtime {

bool saveInspectionMap(const Localization& localization, core::InspectionStore& store, std::string* error) {
    if (localization.sweeps() == 0) {
        if (error) *error = "There is no map to save: SLAM had no LiDAR sweep.";
        return false;
    }
    if (!localization.saveMap(mapsFolder(store.dir()), error)) return false;
    recordMapFiles(store);
    return true;
}

void recordMapFiles(core::InspectionStore& store) {
    std::set<std::string> known;
    for (const core::MapFileRecord& f : store.mapFiles()) known.insert(f.path);
    const core::Timestamp now = core::wallNow();
    using K = core::MapFileKind;
    for (const auto& [kind, name] : {std::pair{K::PointsPcd, "map.pcd"}, std::pair{K::OctomapBt, "map.bt"},
                                     std::pair{K::PoseGraphJson, "graph.json"},
                                     std::pair{K::GridPgm, "map.pgm"}}) {
        const std::filesystem::path file = mapsFolder(store.dir()) / name;
        const std::string path = file.lexically_relative(store.dir()).generic_string();
        if (!known.count(path) && std::filesystem::is_regular_file(file))
            store.addMapFile({0, kind, path, now});
    }
}

}  // namespace sitewalk::runtime
