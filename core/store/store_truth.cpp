// The simulator's truth about each frame (table frame_truth), read by evaluation only.
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/store/inspection_store.hpp"
#include "core/store/sqlite_util.hpp"
#include "core/store/store_rows.hpp"

namespace sitewalk::core {

namespace {

constexpr int kTruthTableSince = 5;  // schema version that moved the truth out of frames
constexpr int kViewsSince = 6;       // ... and that added each hazard's box and place

// Every select gives frame_id, label, hazards, px..qz, views, with the frame as `f` for WHERE
// and ORDER BY.
const char* truthColumns(int schema_version) {
    if (schema_version >= kViewsSince)
        return "SELECT t.frame_id, t.label, t.hazards, t.px, t.py, t.pz, t.qw, t.qx, t.qy, t.qz, t.views "
               "FROM frame_truth t JOIN frames f ON f.id = t.frame_id WHERE 1 ";
    if (schema_version >= kTruthTableSince)
        return "SELECT t.frame_id, t.label, t.hazards, t.px, t.py, t.pz, t.qw, t.qx, t.qy, t.qz, '[]' "
               "FROM frame_truth t JOIN frames f ON f.id = t.frame_id WHERE 1 ";
    // Schema 3 and 4 kept the label and hazards in the frame row (and no pose); a frame whose
    // columns say nothing has no truth, the same rule the migration to version 5 applies.
    return "SELECT f.id, f.gt_label, f.gt_hazards, NULL, NULL, NULL, NULL, NULL, NULL, NULL, '[]' "
           "FROM frames f WHERE (f.gt_label IS NOT NULL OR f.gt_hazards <> '[]') ";
}

// The views column: [{"id": "A4", "box": [x0, y0, x1, y1] or null, "position": [x, y, z] or null}].
nlohmann::json viewsJson(const std::vector<TrueHazardView>& views) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& v : views) {
        nlohmann::json j{{"id", v.hazard_id}, {"box", nullptr}, {"position", nullptr}};
        if (v.box) j["box"] = {v.box->x0, v.box->y0, v.box->x1, v.box->y1};
        if (v.position) j["position"] = {v.position->x(), v.position->y(), v.position->z()};
        out.push_back(std::move(j));
    }
    return out;
}

// What cannot be read (a changed database) reads as no box or no place, never as a wrong one.
std::vector<TrueHazardView> viewsFromJson(const std::string& text) {
    std::vector<TrueHazardView> out;
    const auto j = nlohmann::json::parse(text, nullptr, false);
    if (!j.is_array()) return out;
    auto numbers = [](const nlohmann::json& a, std::size_t n) {
        std::vector<double> v;
        if (!a.is_array() || a.size() != n) return v;
        for (const auto& x : a) {
            if (!x.is_number()) return std::vector<double>{};
            v.push_back(x.get<double>());
        }
        return v;
    };
    for (const auto& e : j) {
        if (!e.is_object() || !e.contains("id") || !e["id"].is_string()) continue;
        TrueHazardView v;
        v.hazard_id = e["id"].get<std::string>();
        if (const auto b = numbers(e.value("box", nlohmann::json()), 4); b.size() == 4)
            v.box = ImageBox::checked(b[0], b[1], b[2], b[3]);
        if (const auto p = numbers(e.value("position", nlohmann::json()), 3);
            p.size() == 3 && std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
            v.position = Eigen::Vector3d(p[0], p[1], p[2]);
        out.push_back(std::move(v));
    }
    return out;
}

FrameTruth readTruth(const sql::Stmt& q) {
    FrameTruth t;
    t.frame_id = q.i64(0);
    t.label = q.optWord<SafetyLabel>(1);
    const auto hazards = nlohmann::json::parse(q.text(2), nullptr, false);
    if (hazards.is_array())
        for (const auto& h : hazards)
            if (h.is_string()) t.hazards.push_back(h.get<std::string>());
    if (!q.isNull(3)) t.pose = rows::pose(q, 3);
    t.views = viewsFromJson(q.text(10));
    return t;
}

}  // namespace

void InspectionStore::setFrameTruth(const FrameTruth& truth) {
    if (readOnly())
        throw StoreError(StoreError::Kind::ReadOnly, "The inspection is open read-only: its ground truth cannot be "
                                                     "changed. Open it for writing to change it.");
    sql::Stmt exists(db_, "SELECT 1 FROM frames WHERE id = ?");
    exists.bind(1, truth.frame_id);
    if (!exists.step())
        throw StoreError(StoreError::Kind::Invalid, "Cannot store the ground truth of frame " +
                                                        std::to_string(truth.frame_id) +
                                                        ": the inspection has no such frame. Add the frame first.");
    sql::Stmt ins(db_, "INSERT OR REPLACE INTO frame_truth (frame_id, label, hazards, px, py, pz, qw, qx, qy, qz, views) "
                       "VALUES (?,?,?,?,?,?,?,?,?,?,?)");
    ins.bind(1, truth.frame_id);
    ins.bind(2, truth.label);
    ins.bind(3, nlohmann::json(truth.hazards).dump());
    rows::bindPose(ins, 4, truth.pose);
    ins.bind(11, viewsJson(truth.views).dump());
    ins.run();
}

std::optional<FrameTruth> InspectionStore::frameTruth(Id frame_id) const {
    sql::Stmt q(db_, std::string(truthColumns(schemaVersion())) + "AND f.id = ?");
    q.bind(1, frame_id);
    if (!q.step()) return std::nullopt;
    return readTruth(q);
}

std::vector<FrameTruth> InspectionStore::frameTruths() const {
    sql::Stmt q(db_, std::string(truthColumns(schemaVersion())) + "ORDER BY f.idx");
    std::vector<FrameTruth> out;
    while (q.step()) out.push_back(readTruth(q));
    return out;
}

}  // namespace sitewalk::core
