// The report, its findings, the audit log of human edits, and the trace queries.
#include <sqlite3.h>

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>

#include "core/store/inspection_store.hpp"
#include "core/store/sqlite_util.hpp"
#include "core/store/store_rows.hpp"

namespace sitewalk::core {

Id InspectionStore::addReport(const ReportRecord& r) {
    Id id = 0;
    transaction([&] {
        sql::Stmt(db_, "INSERT INTO reports (format, rendered_text, model_call_id, created_at_ns) VALUES (?, ?, ?, ?)")
            .bind(1, r.format).bind(2, r.rendered_text).bind(3, r.model_call_id)
            .bind(4, r.created_at.ns ? r.created_at.ns : wallNow().ns).run();
        id = sqlite3_last_insert_rowid(db_);
        report_event_ = id;  // the newest report of the transaction is the one announced
    });
    return id;
}

std::optional<ReportRecord> InspectionStore::latestReport() const {
    sql::Stmt q(db_, "SELECT id, format, rendered_text, model_call_id, created_at_ns FROM reports ORDER BY id DESC LIMIT 1");
    if (!q.step()) return std::nullopt;
    return ReportRecord{q.i64(0), q.word<ReportFormat>(1), q.text(2), q.optI64(3), {q.i64(4)}};
}

// ---- findings -------------------------------------------------------------------------

// A place as the audit log shows it: "floor 1.20 -3.40 0.00 ±0.45" (map frame, metres).
static std::string placeText(const std::optional<HazardPlace>& p) {
    if (!p) return "";
    char buf[128];
    std::snprintf(buf, sizeof buf, "%s %.2f %.2f %.2f \u00b1%.2f", toString(p->kind), p->position.x(), p->position.y(),
                  p->position.z(), p->uncertainty_m);
    return buf;
}

static void writeFindingLinks(sqlite3* db, const FindingRecord& f) {
    sql::Stmt(db, "DELETE FROM finding_frames WHERE finding_id = ?").bind(1, f.id).run();
    sql::Stmt(db, "DELETE FROM finding_clauses WHERE finding_id = ?").bind(1, f.id).run();
    sql::Stmt fr(db, "INSERT OR IGNORE INTO finding_frames (finding_id, frame_id) VALUES (?, ?)");
    for (Id frame : f.frame_ids) {
        fr.reset();
        fr.bind(1, f.id).bind(2, frame).run();
    }
    sql::Stmt cl(db, "INSERT OR IGNORE INTO finding_clauses (finding_id, clause_id) VALUES (?, ?)");
    for (const auto& c : f.clause_ids) {
        cl.reset();
        cl.bind(1, f.id).bind(2, c).run();
    }
}

Id InspectionStore::addFinding(const FindingRecord& in) {
    FindingRecord f = in;
    transaction([&] {
        sql::Stmt ins(db_, "INSERT INTO findings (report_id, status, title, text, severity, category, corrective_action, "
                           "responsible, due_date, origin, flags, locked, place_kind, place_px, place_py, place_pz, "
                           "place_bx, place_by, place_bz, place_uncertainty_m, notes) "
                           "VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
        ins.bind(1, f.report_id).bind(2, f.status).bind(3, f.title).bind(4, f.text).bind(5, f.severity);
        ins.bind(6, f.category).bind(7, f.corrective_action).bind(8, f.responsible).bind(9, f.due_date);
        ins.bind(10, f.origin).bind(11, f.flags).bind(12, f.locked ? 1 : 0);
        rows::bindPlace(ins, 13, f.place);
        ins.bind(21, f.notes);
        ins.run();
        f.id = sqlite3_last_insert_rowid(db_);
        writeFindingLinks(db_, f);
    });
    return f.id;
}

constexpr int kFindingPlaceSince = 6;  // schema version that gave findings a place
constexpr int kFindingNotesSince = 7;  // ... and notes

// Inspections before schema 6 have no place and before 7 no notes: the same columns read
// as NULL (a NULL reads as "").
static std::string findingColumns(int schema_version) {
    return std::string("SELECT id, report_id, status, title, text, severity, category, corrective_action, responsible, "
                       "due_date, origin, flags, locked, ") +
           (schema_version >= kFindingPlaceSince
                ? "place_kind, place_px, place_py, place_pz, place_bx, place_by, place_bz, place_uncertainty_m, "
                : "NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, ") +
           (schema_version >= kFindingNotesSince ? "notes " : "NULL ") + "FROM findings ";
}

static FindingRecord readFinding(sqlite3* db, const sql::Stmt& q) {
    FindingRecord f;
    f.id = q.i64(0); f.report_id = q.optI64(1); f.status = q.word<FindingStatus>(2); f.title = q.text(3); f.text = q.text(4);
    f.severity = static_cast<int>(q.i64(5)); f.category = q.text(6); f.corrective_action = q.text(7);
    f.responsible = q.text(8); f.due_date = q.text(9); f.origin = q.word<FindingOrigin>(10); f.flags = q.text(11);
    f.locked = q.i64(12) != 0;
    f.place = rows::place(q, 13);
    f.notes = q.text(21);
    sql::Stmt fr(db, "SELECT ff.frame_id FROM finding_frames ff JOIN frames fr ON fr.id = ff.frame_id "
                     "WHERE ff.finding_id = ? ORDER BY fr.idx");
    fr.bind(1, f.id);
    while (fr.step()) f.frame_ids.push_back(fr.i64(0));
    sql::Stmt cl(db, "SELECT clause_id FROM finding_clauses WHERE finding_id = ? ORDER BY clause_id");
    cl.bind(1, f.id);
    while (cl.step()) f.clause_ids.push_back(cl.text(0));
    return f;
}

std::optional<FindingRecord> InspectionStore::finding(Id id) const {
    sql::Stmt q(db_, findingColumns(schemaVersion()) + "WHERE id = ?");
    q.bind(1, id);
    if (!q.step()) return std::nullopt;
    return readFinding(db_, q);
}

std::vector<FindingRecord> InspectionStore::findings(std::optional<Id> report_id) const {
    sql::Stmt q(db_, findingColumns(schemaVersion()) + (report_id ? "WHERE report_id = ? ORDER BY id" : "ORDER BY id"));
    if (report_id) q.bind(1, *report_id);
    std::vector<FindingRecord> out;
    while (q.step()) out.push_back(readFinding(db_, q));
    return out;
}

void InspectionStore::updateFinding(const FindingRecord& f, const std::string& who) {
    transaction([&] {
        const auto old = finding(f.id);
        if (!old) throw StoreError(StoreError::Kind::Invalid, "Finding " + std::to_string(f.id) + " no longer exists.");
        const Timestamp at = wallNow();
        auto log = [&](const char* field, const std::string& a, const std::string& b) {
            if (a != b) logEdit({0, AuditEntity::Finding, f.id, field, a, b, who, at});
        };
        log("status", toString(old->status), toString(f.status));
        log("title", old->title, f.title);
        log("text", old->text, f.text);
        log("severity", std::to_string(old->severity), std::to_string(f.severity));
        log("category", old->category, f.category);
        log("corrective_action", old->corrective_action, f.corrective_action);
        log("responsible", old->responsible, f.responsible);
        log("due_date", old->due_date, f.due_date);
        log("notes", old->notes, f.notes);
        log("locked", old->locked ? "1" : "0", f.locked ? "1" : "0");
        log("flags", old->flags, f.flags);
        auto sortedFrames = [](std::vector<Id> v) { std::sort(v.begin(), v.end()); return nlohmann::json(v).dump(); };
        auto sortedClauses = [](std::vector<std::string> v) {
            std::sort(v.begin(), v.end());
            return nlohmann::json(v).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
        };
        log("frames", sortedFrames(old->frame_ids), sortedFrames(f.frame_ids));
        log("clauses", sortedClauses(old->clause_ids), sortedClauses(f.clause_ids));
        log("place", placeText(old->place), placeText(f.place));
        sql::Stmt up(db_, "UPDATE findings SET report_id = ?, status = ?, title = ?, text = ?, severity = ?, category = ?, "
                          "corrective_action = ?, responsible = ?, due_date = ?, origin = ?, flags = ?, locked = ?, "
                          "place_kind = ?, place_px = ?, place_py = ?, place_pz = ?, place_bx = ?, place_by = ?, "
                          "place_bz = ?, place_uncertainty_m = ?, notes = ? WHERE id = ?");
        up.bind(1, f.report_id).bind(2, f.status).bind(3, f.title).bind(4, f.text).bind(5, f.severity);
        up.bind(6, f.category).bind(7, f.corrective_action).bind(8, f.responsible).bind(9, f.due_date);
        up.bind(10, f.origin).bind(11, f.flags).bind(12, f.locked ? 1 : 0);
        rows::bindPlace(up, 13, f.place);
        up.bind(21, f.notes).bind(22, f.id).run();
        writeFindingLinks(db_, f);
        if (old->status != f.status) recordStatusEvent(*old, f, who);
    });
}

void InspectionStore::deleteFinding(Id finding_id, const std::string& who) {
    transaction([&] {
        const auto old = finding(finding_id);
        if (!old) return;
        // What the audit log (and the reports' edit history) shows of a deleted finding.
        nlohmann::json snapshot{{"title", old->title}, {"status", toString(old->status)}, {"text", old->text},
                                {"frames", old->frame_ids}, {"clauses", old->clause_ids}};
        // Someone else's store may hold text that is not UTF-8: dump() would throw on it.
        logEdit({0, AuditEntity::Finding, finding_id, "deleted",
                 snapshot.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), "", who, wallNow()});
        sql::Stmt(db_, "DELETE FROM findings WHERE id = ?").bind(1, finding_id).run();
    });
}

// ---- audit log ------------------------------------------------------------------------

Id InspectionStore::logEdit(const AuditEntry& e) {
    sql::Stmt(db_, "INSERT INTO audit_log (entity, entity_id, field, old_value, new_value, who, at_ns) "
                   "VALUES (?, ?, ?, ?, ?, ?, ?)")
        .bind(1, e.entity).bind(2, e.entity_id).bind(3, e.field).bind(4, e.old_value).bind(5, e.new_value)
        .bind(6, e.who).bind(7, e.at.ns ? e.at.ns : wallNow().ns).run();
    return sqlite3_last_insert_rowid(db_);
}

std::vector<AuditEntry> InspectionStore::auditLog() const {
    sql::Stmt q(db_, "SELECT id, entity, entity_id, field, old_value, new_value, who, at_ns FROM audit_log ORDER BY id");
    std::vector<AuditEntry> out;
    while (q.step())
        out.push_back({q.i64(0), q.word<AuditEntity>(1), q.i64(2), q.text(3), q.text(4), q.text(5), q.text(6), {q.i64(7)}});
    return out;
}

// ---- trace ----------------------------------------------------------------------------

FrameTrace InspectionStore::traceFrame(Id frame_id) const {
    FrameTrace t;
    auto f = frame(frame_id);
    if (!f) throw StoreError(StoreError::Kind::Invalid, "Frame " + std::to_string(frame_id) + " is not in this inspection.");
    t.frame = std::move(*f);
    t.caption = latestCaption(frame_id);
    t.retrieval = latestRetrieval(frame_id);
    t.rules = latestRuleSet(frame_id);
    t.assessment = latestAssessment(frame_id);
    t.override_ = override_(frame_id);
    t.skip = skip(frame_id);

    std::set<std::string> clause_ids;
    if (t.retrieval)
        for (const auto& c : t.retrieval->clauses) clause_ids.insert(c.clause_id);
    if (t.rules)
        for (const auto& r : t.rules->rules) clause_ids.insert(r.clause_ids.begin(), r.clause_ids.end());
    for (const auto& id : clause_ids)
        if (auto c = clause(id)) t.clauses.push_back(std::move(*c));

    std::set<Id> call_ids;
    if (t.caption && t.caption->model_call_id) call_ids.insert(*t.caption->model_call_id);
    if (t.rules && t.rules->model_call_id) call_ids.insert(*t.rules->model_call_id);
    if (t.assessment && t.assessment->model_call_id) call_ids.insert(*t.assessment->model_call_id);
    for (Id id : call_ids)
        if (auto c = modelCall(id)) t.calls.push_back(std::move(*c));

    sql::Stmt q(db_, "SELECT finding_id FROM finding_frames WHERE frame_id = ? ORDER BY finding_id");
    q.bind(1, frame_id);
    while (q.step()) t.finding_ids.push_back(q.i64(0));
    return t;
}

FindingTrace InspectionStore::traceFinding(Id finding_id) const {
    FindingTrace t;
    auto f = finding(finding_id);
    if (!f) throw StoreError(StoreError::Kind::Invalid, "Finding " + std::to_string(finding_id) + " no longer exists.");
    t.finding = std::move(*f);
    for (const auto& id : t.finding.clause_ids)
        if (auto c = clause(id)) t.clauses.push_back(std::move(*c));
    for (Id frame_id : t.finding.frame_ids) t.frames.push_back(traceFrame(frame_id));
    return t;
}

}  // namespace sitewalk::core
