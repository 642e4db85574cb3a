// The stages' artifacts: clauses, model calls, captions, retrievals, rules, assessments,
// the frames the frame selection skipped, and the inspector's verdict overrides.
#include <sqlite3.h>

#include "core/store/inspection_store.hpp"
#include "core/store/sqlite_util.hpp"
#include "core/store/store_rows.hpp"

namespace sitewalk::core {

void InspectionStore::upsertClause(const ClauseRecord& c) {
    sql::Stmt(db_, "INSERT INTO clauses (clause_id, section, title, text) VALUES (?, ?, ?, ?) "
                   "ON CONFLICT(clause_id) DO UPDATE SET section = excluded.section, title = excluded.title, "
                   "text = excluded.text")
        .bind(1, c.clause_id).bind(2, c.section).bind(3, c.title).bind(4, c.text).run();
}

std::optional<ClauseRecord> InspectionStore::clause(const std::string& clause_id) const {
    sql::Stmt q(db_, "SELECT clause_id, section, title, text FROM clauses WHERE clause_id = ?");
    q.bind(1, clause_id);
    if (!q.step()) return std::nullopt;
    return ClauseRecord{q.text(0), q.text(1), q.text(2), q.text(3)};
}

// ---- model calls ----------------------------------------------------------------------

static constexpr const char* kCallColumns =
    "SELECT id, frame_id, stage, model, model_digest, template_id, template_version, prompt_hash, options_json, "
    "started_at_ns, duration_ms, load_ms, prompt_tokens, eval_tokens, raw_reply, thinking, error FROM model_calls ";

static ModelCallRecord readCall(const sql::Stmt& q) {
    ModelCallRecord c;
    c.id = q.i64(0); c.frame_id = q.optI64(1); c.stage = q.word<ModelStage>(2); c.model = q.text(3); c.model_digest = q.text(4);
    c.template_id = q.text(5); c.template_version = static_cast<int>(q.i64(6)); c.prompt_hash = q.text(7);
    c.options_json = q.text(8); c.started_at = {q.i64(9)}; c.duration_ms = q.f64(10); c.load_ms = q.f64(11);
    c.prompt_tokens = static_cast<int>(q.i64(12)); c.eval_tokens = static_cast<int>(q.i64(13));
    c.raw_reply = q.text(14); c.thinking = q.text(15); c.error = q.text(16);
    return c;
}

Id InspectionStore::addModelCall(const ModelCallRecord& c) {
    sql::Stmt ins(db_, "INSERT INTO model_calls (frame_id, stage, model, model_digest, template_id, template_version, "
                       "prompt_hash, options_json, started_at_ns, duration_ms, load_ms, prompt_tokens, eval_tokens, "
                       "raw_reply, thinking, error) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
    ins.bind(1, c.frame_id).bind(2, c.stage).bind(3, c.model).bind(4, c.model_digest).bind(5, c.template_id);
    ins.bind(6, c.template_version).bind(7, c.prompt_hash).bind(8, c.options_json).bind(9, c.started_at.ns);
    ins.bind(10, c.duration_ms).bind(11, c.load_ms).bind(12, c.prompt_tokens).bind(13, c.eval_tokens);
    ins.bind(14, c.raw_reply).bind(15, c.thinking).bind(16, c.error).run();
    return sqlite3_last_insert_rowid(db_);
}

std::optional<ModelCallRecord> InspectionStore::modelCall(Id id) const {
    sql::Stmt q(db_, std::string(kCallColumns) + "WHERE id = ?");
    q.bind(1, id);
    if (!q.step()) return std::nullopt;
    return readCall(q);
}

std::vector<ModelCallRecord> InspectionStore::modelCalls(std::optional<Id> frame_id) const {
    sql::Stmt q(db_, std::string(kCallColumns) + (frame_id ? "WHERE frame_id = ? ORDER BY id" : "ORDER BY id"));
    if (frame_id) q.bind(1, *frame_id);
    std::vector<ModelCallRecord> out;
    while (q.step()) out.push_back(readCall(q));
    return out;
}

// ---- captions and retrievals ---------------------------------------------------------

Id InspectionStore::addCaption(const CaptionRecord& c) {
    sql::Stmt(db_, "INSERT INTO captions (frame_id, text, model_call_id) VALUES (?, ?, ?)")
        .bind(1, c.frame_id).bind(2, c.text).bind(3, c.model_call_id).run();
    return sqlite3_last_insert_rowid(db_);
}

std::optional<CaptionRecord> InspectionStore::latestCaption(Id frame_id) const {
    sql::Stmt q(db_, "SELECT id, frame_id, text, model_call_id FROM captions WHERE frame_id = ? ORDER BY id DESC LIMIT 1");
    q.bind(1, frame_id);
    if (!q.step()) return std::nullopt;
    return CaptionRecord{q.i64(0), q.i64(1), q.text(2), q.optI64(3)};
}

Id InspectionStore::addRetrieval(const RetrievalRecord& r) {
    Id id = 0;
    transaction([&] {
        sql::Stmt(db_, "INSERT INTO retrievals (frame_id, caption_id, query, mode) VALUES (?, ?, ?, ?)")
            .bind(1, r.frame_id).bind(2, r.caption_id).bind(3, r.query).bind(4, r.mode).run();
        id = sqlite3_last_insert_rowid(db_);
        sql::Stmt ins(db_, "INSERT INTO retrieved_clauses (retrieval_id, rank, clause_id, score) VALUES (?, ?, ?, ?)");
        for (std::size_t i = 0; i < r.clauses.size(); ++i) {
            ins.reset();
            ins.bind(1, id).bind(2, static_cast<std::int64_t>(i)).bind(3, r.clauses[i].clause_id).bind(4, r.clauses[i].score);
            ins.run();
        }
    });
    return id;
}

std::optional<RetrievalRecord> InspectionStore::latestRetrieval(Id frame_id) const {
    sql::Stmt q(db_, "SELECT id, frame_id, caption_id, query, mode FROM retrievals WHERE frame_id = ? "
                     "ORDER BY id DESC LIMIT 1");
    q.bind(1, frame_id);
    if (!q.step()) return std::nullopt;
    RetrievalRecord r{q.i64(0), q.i64(1), q.optI64(2), q.text(3), q.word<RetrievalMode>(4), {}};
    sql::Stmt c(db_, "SELECT clause_id, score FROM retrieved_clauses WHERE retrieval_id = ? ORDER BY rank");
    c.bind(1, r.id);
    while (c.step()) r.clauses.push_back({c.text(0), c.f64(1)});
    return r;
}

// ---- rules ----------------------------------------------------------------------------

Id InspectionStore::addRuleSet(const RuleSetRecord& rs) {
    Id id = 0;
    transaction([&] {
        sql::Stmt(db_, "INSERT INTO rule_sets (frame_id, caption_id, retrieval_id, model_call_id) VALUES (?, ?, ?, ?)")
            .bind(1, rs.frame_id).bind(2, rs.caption_id).bind(3, rs.retrieval_id).bind(4, rs.model_call_id).run();
        id = sqlite3_last_insert_rowid(db_);
        sql::Stmt rule(db_, "INSERT INTO rules (rule_set_id, kind, position, principle, criterion, flags) "
                            "VALUES (?, ?, ?, ?, ?, ?)");
        sql::Stmt cite(db_, "INSERT OR IGNORE INTO rule_clauses (rule_id, clause_id) VALUES (?, ?)");
        for (const auto& r : rs.rules) {
            rule.reset();
            rule.bind(1, id).bind(2, r.kind).bind(3, r.position).bind(4, r.principle).bind(5, r.criterion).bind(6, r.flags);
            rule.run();
            const Id rule_id = sqlite3_last_insert_rowid(db_);
            for (const auto& c : r.clause_ids) {
                cite.reset();
                cite.bind(1, rule_id).bind(2, c).run();
            }
        }
    });
    return id;
}

static std::vector<std::string> ruleClauses(sqlite3* db, Id rule_id) {
    sql::Stmt q(db, "SELECT clause_id FROM rule_clauses WHERE rule_id = ? ORDER BY clause_id");
    q.bind(1, rule_id);
    std::vector<std::string> out;
    while (q.step()) out.push_back(q.text(0));
    return out;
}

std::optional<RuleRecord> InspectionStore::rule(Id rule_id) const {
    sql::Stmt q(db_, "SELECT id, kind, position, principle, criterion, flags FROM rules WHERE id = ?");
    q.bind(1, rule_id);
    if (!q.step()) return std::nullopt;
    RuleRecord r{q.i64(0), q.word<SafetyLabel>(1), static_cast<int>(q.i64(2)), q.text(3), q.text(4), {}, q.text(5)};
    r.clause_ids = ruleClauses(db_, r.id);
    return r;
}

std::optional<RuleSetRecord> InspectionStore::latestRuleSet(Id frame_id) const {
    sql::Stmt q(db_, "SELECT id, frame_id, caption_id, retrieval_id, model_call_id FROM rule_sets WHERE frame_id = ? "
                     "ORDER BY id DESC LIMIT 1");
    q.bind(1, frame_id);
    if (!q.step()) return std::nullopt;
    RuleSetRecord rs{q.i64(0), q.i64(1), q.optI64(2), q.optI64(3), q.optI64(4), {}};
    sql::Stmt r(db_, "SELECT id, kind, position, principle, criterion, flags FROM rules WHERE rule_set_id = ? "
                     "ORDER BY kind DESC, position");
    r.bind(1, rs.id);
    while (r.step()) {
        RuleRecord rule{r.i64(0), r.word<SafetyLabel>(1), static_cast<int>(r.i64(2)), r.text(3), r.text(4), {}, r.text(5)};
        rule.clause_ids = ruleClauses(db_, rule.id);
        rs.rules.push_back(std::move(rule));
    }
    return rs;
}

// ---- assessments ----------------------------------------------------------------------

namespace {
constexpr int kPlacesSince = 6;  // schema version that added boxes and places
}

Id InspectionStore::addAssessment(const AssessmentRecord& a) {
    Id id = 0;
    transaction([&] {
        sql::Stmt ins(db_, "INSERT INTO assessments (frame_id, rule_set_id, status, severity, label, reason, cited_rule_id, "
                           "model_call_id, category, box_x0, box_y0, box_x1, box_y1) "
                           "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
        ins.bind(1, a.frame_id).bind(2, a.rule_set_id).bind(3, a.status).bind(4, a.severity).bindOrEmpty(5, a.label)
            .bind(6, a.reason).bind(7, a.cited_rule_id).bind(8, a.model_call_id).bindOrEmpty(9, a.category);
        rows::bindBox(ins, 10, a.box);
        ins.run();
        id = sqlite3_last_insert_rowid(db_);
        if (a.place) setAssessmentPlace(id, *a.place);
    });
    return id;
}

void InspectionStore::setAssessmentPlace(Id assessment_id, const std::optional<HazardPlace>& place) {
    if (!place) {
        sql::Stmt(db_, "DELETE FROM assessment_places WHERE assessment_id = ?").bind(1, assessment_id).run();
        return;
    }
    sql::Stmt ins(db_, "INSERT OR REPLACE INTO assessment_places (assessment_id, kind, px, py, pz, bx, by, bz, "
                       "uncertainty_m) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)");
    ins.bind(1, assessment_id);
    rows::bindPlace(ins, 2, place);
    ins.run();
}

// Inspections before schema 6 have no boxes or places: the same columns read as NULL.
static std::string assessmentColumns(int schema_version) {
    return std::string("SELECT a.id, a.frame_id, a.rule_set_id, a.status, a.severity, a.label, a.reason, a.cited_rule_id, "
                       "a.model_call_id, a.category, ") +
           (schema_version >= kPlacesSince
                ? "a.box_x0, a.box_y0, a.box_x1, a.box_y1, p.kind, p.px, p.py, p.pz, p.bx, p.by, p.bz, p.uncertainty_m "
                  "FROM assessments a LEFT JOIN assessment_places p ON p.assessment_id = a.id "
                : "NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL FROM assessments a ");
}

static AssessmentRecord readAssessment(const sql::Stmt& q) {
    AssessmentRecord a;
    a.id = q.i64(0);
    a.frame_id = q.i64(1);
    a.rule_set_id = q.optI64(2);
    a.status = q.word<AssessmentStatus>(3);
    a.severity = static_cast<int>(q.i64(4));
    a.label = q.optWord<SafetyLabel>(5);
    a.reason = q.text(6);
    a.cited_rule_id = q.optI64(7);
    a.model_call_id = q.optI64(8);
    a.category = q.optWord<HazardCategory>(9);
    a.box = rows::box(q, 10);
    a.place = rows::place(q, 14);
    return a;
}

std::optional<AssessmentRecord> InspectionStore::latestAssessment(Id frame_id) const {
    sql::Stmt q(db_, assessmentColumns(schemaVersion()) + "WHERE a.frame_id = ? ORDER BY a.id DESC LIMIT 1");
    q.bind(1, frame_id);
    if (!q.step()) return std::nullopt;
    return readAssessment(q);
}

std::vector<AssessmentRecord> InspectionStore::latestAssessments() const {
    sql::Stmt q(db_, assessmentColumns(schemaVersion()) +
                         "JOIN frames f ON f.id = a.frame_id "
                         "WHERE a.id = (SELECT MAX(id) FROM assessments b WHERE b.frame_id = a.frame_id) "
                         "ORDER BY f.idx");
    std::vector<AssessmentRecord> out;
    while (q.step()) out.push_back(readAssessment(q));
    return out;
}

// ---- skipped frames -------------------------------------------------------------------

namespace {
constexpr int kSkipsSince = 4;  // schema version that added frame_skips
}

void InspectionStore::markSkipped(Id frame_id, const std::string& reason, std::optional<Timestamp> at) {
    sql::Stmt(db_, "INSERT INTO frame_skips (frame_id, reason, at_ns) VALUES (?, ?, ?) "
                   "ON CONFLICT(frame_id) DO UPDATE SET reason = excluded.reason, at_ns = excluded.at_ns")
        .bind(1, frame_id).bind(2, reason).bind(3, at.value_or(wallNow()).ns).run();
}

std::optional<FrameSkip> InspectionStore::skip(Id frame_id) const {
    if (schemaVersion() < kSkipsSince) return std::nullopt;
    sql::Stmt q(db_, "SELECT frame_id, reason, at_ns FROM frame_skips WHERE frame_id = ?");
    q.bind(1, frame_id);
    if (!q.step()) return std::nullopt;
    return FrameSkip{q.i64(0), q.text(1), {q.i64(2)}};
}

std::vector<FrameSkip> InspectionStore::skips() const {
    std::vector<FrameSkip> out;
    if (schemaVersion() < kSkipsSince) return out;
    sql::Stmt q(db_, "SELECT s.frame_id, s.reason, s.at_ns FROM frame_skips s JOIN frames f ON f.id = s.frame_id "
                     "ORDER BY f.idx");
    while (q.step()) out.push_back(FrameSkip{q.i64(0), q.text(1), {q.i64(2)}});
    return out;
}

// ---- overrides ------------------------------------------------------------------------

void InspectionStore::setOverride(const FrameOverride& o, bool log_edit) {
    transaction([&] {
        const auto old = override_(o.frame_id);
        const Timestamp at = o.at.ns ? o.at : wallNow();
        sql::Stmt(db_, "INSERT INTO frame_overrides (frame_id, label, reason, who, at_ns) VALUES (?, ?, ?, ?, ?) "
                       "ON CONFLICT(frame_id) DO UPDATE SET label = excluded.label, reason = excluded.reason, "
                       "who = excluded.who, at_ns = excluded.at_ns")
            .bind(1, o.frame_id).bind(2, o.label).bind(3, o.reason).bind(4, o.who).bind(5, at.ns).run();
        if (log_edit)
            logEdit({0, AuditEntity::Frame, o.frame_id, "verdict_override", old ? toString(old->label) : "",
                     toString(o.label), o.who, at});
    });
}

void InspectionStore::clearOverride(Id frame_id, const std::string& who) {
    transaction([&] {
        const auto old = override_(frame_id);
        if (!old) return;
        sql::Stmt(db_, "DELETE FROM frame_overrides WHERE frame_id = ?").bind(1, frame_id).run();
        logEdit({0, AuditEntity::Frame, frame_id, "verdict_override", toString(old->label), "", who, wallNow()});
    });
}

std::optional<FrameOverride> InspectionStore::override_(Id frame_id) const {
    sql::Stmt q(db_, "SELECT frame_id, label, reason, who, at_ns FROM frame_overrides WHERE frame_id = ?");
    q.bind(1, frame_id);
    if (!q.step()) return std::nullopt;
    return FrameOverride{q.i64(0), q.word<SafetyLabel>(1), q.text(2), q.text(3), {q.i64(4)}};
}

}  // namespace sitewalk::core
