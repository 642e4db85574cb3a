// The webhook of an inspection and its outbox of events (schema 8). An event is written in
// the transaction of what it announces, so a report or a status change is never stored
// without its event, nor an event without it; runtime/webhook_sender.hpp sends them.
#include <sqlite3.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <nlohmann/json.hpp>

#include "core/store/inspection_store.hpp"
#include "core/store/sqlite_util.hpp"
#include "core/store/store_rows.hpp"

namespace sitewalk::core {

namespace {

constexpr int kWebhookSince = 8;  // schema version that added the webhook and its outbox

// "2026-12-25T06:40:12.345Z": UTC, milliseconds.
std::string isoTime(Timestamp t) {
    const std::time_t secs = static_cast<std::time_t>(t.ns / 1'000'000'000);
    std::tm tm{};
    gmtime_r(&secs, &tm);
    char buf[96];
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                  tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<int>((t.ns / 1'000'000) % 1000));
    return buf;
}

// Someone else's store may hold text that is not UTF-8: dump() would throw on it.
std::string jsonText(const nlohmann::json& j) { return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }

constexpr const char* kEventColumns =
    "SELECT id, event_id, type, body, created_at_ns, state, attempts, next_attempt_ns, lease_until_ns, last_error, "
    "last_status, delivered_at_ns FROM webhook_events ";

WebhookEventRecord readEvent(const sql::Stmt& q) {
    WebhookEventRecord e;
    e.id = q.i64(0);
    e.event_id = q.text(1);
    e.type = q.word<WebhookEvent>(2);
    e.body = q.text(3);
    e.created_at = {q.i64(4)};
    e.state = q.word<DeliveryState>(5);
    e.attempts = static_cast<int>(q.i64(6));
    e.next_attempt = {q.i64(7)};
    e.lease_until = {q.i64(8)};
    e.last_error = q.text(9);
    if (const auto s = q.optI64(10)) e.last_status = static_cast<int>(*s);
    if (const auto d = q.optI64(11)) e.delivered_at = Timestamp{*d};
    return e;
}

// Writes one event: the common part of every body (id, type, sequence, time, inspection), then
// `fields`. Pending when a webhook is set, held when none is.
void writeEvent(sqlite3* db, const InspectionInfo& info, WebhookEvent type, const nlohmann::json& fields) {
    const std::string event_id = rows::newUuid();
    const Timestamp now = wallNow();
    sql::Stmt ins(db, "INSERT INTO webhook_events (event_id, type, body, created_at_ns, state, next_attempt_ns) "
                      "VALUES (?, ?, '{}', ?, CASE WHEN EXISTS (SELECT 1 FROM webhook) THEN 'pending' ELSE 'held' END, ?)");
    ins.bind(1, event_id).bind(2, type).bind(3, now.ns).bind(4, now.ns).run();
    const Id sequence = sqlite3_last_insert_rowid(db);
    nlohmann::json body{{"id", event_id},
                        {"type", toString(type)},
                        {"sequence", sequence},
                        {"created_at", isoTime(now)},
                        {"inspection", {{"uuid", info.uuid}, {"site", info.site}, {"inspector", info.inspector}}}};
    for (const auto& [key, value] : fields.items()) body[key] = value;
    sql::Stmt(db, "UPDATE webhook_events SET body = ? WHERE id = ?").bind(1, jsonText(body)).bind(2, sequence).run();
}

}  // namespace

void InspectionStore::recordReportEvent(Id report_id) {
    sql::Stmt r(db_, "SELECT format, created_at_ns FROM reports WHERE id = ?");
    r.bind(1, report_id);
    if (!r.step()) return;
    nlohmann::json by_status = nlohmann::json::object();
    for (const auto status : allValues<FindingStatus>()) by_status[toString(status)] = 0;
    int count = 0, highest = 0;
    sql::Stmt f(db_, "SELECT status, COUNT(*), MAX(severity) FROM findings GROUP BY status");
    while (f.step()) {
        by_status[toString(f.word<FindingStatus>(0))] = f.i64(1);
        count += static_cast<int>(f.i64(1));
        highest = std::max(highest, static_cast<int>(f.i64(2)));
    }
    // Frames by their latest verdict, so a report with no findings because no frame could be
    // assessed is not read as a clean walk.
    int assessed = 0, failed = 0;
    for (const auto& a : latestAssessments()) (a.status == AssessmentStatus::Failed ? failed : assessed) += 1;
    writeEvent(db_, info(), WebhookEvent::ReportReady,
               {{"report",
                 {{"id", report_id},
                  {"frames_assessed", assessed},
                  {"frames_failed", failed},
                  {"analysis_failed", failed > 0 && assessed == 0},
                  {"format", r.text(0)},
                  {"created_at", isoTime({r.i64(1)})},
                  {"findings", count},
                  {"findings_by_status", by_status},
                  {"highest_severity", highest}}}});
}

void InspectionStore::recordStatusEvent(const FindingRecord& before, const FindingRecord& after, const std::string& who) {
    // Its place in the findings list as the console numbers it (4.1, 4.2 ... in id order).
    sql::Stmt n(db_, "SELECT COUNT(*) FROM findings WHERE id <= ?");
    n.bind(1, after.id);
    n.step();
    writeEvent(db_, info(), WebhookEvent::FindingStatusChanged,
               {{"finding",
                 {{"id", after.id},
                  {"number", n.i64(0)},
                  {"title", after.title},
                  {"severity", after.severity},
                  {"category", after.category}}},
                {"change", {{"from", toString(before.status)}, {"to", toString(after.status)}, {"by", who}}}});
}

std::optional<WebhookTarget> InspectionStore::webhook() const {
    if (schemaVersion() < kWebhookSince) return std::nullopt;
    sql::Stmt q(db_, "SELECT url, allow_plain_http, set_at_ns FROM webhook WHERE id = 1");
    if (!q.step()) return std::nullopt;
    return WebhookTarget{q.text(0), q.i64(1) != 0, {q.i64(2)}};
}

void InspectionStore::setWebhook(const WebhookTarget& target, bool send_held) {
    transaction([&] {
        sql::Stmt(db_, "INSERT OR REPLACE INTO webhook (id, url, allow_plain_http, set_at_ns) VALUES (1, ?, ?, ?)")
            .bind(1, target.url).bind(2, target.allow_plain_http ? 1 : 0)
            .bind(3, target.set_at.ns ? target.set_at.ns : wallNow().ns).run();
        if (send_held)
            sql::Stmt(db_, "UPDATE webhook_events SET state = 'pending', next_attempt_ns = ? WHERE state = 'held'")
                .bind(1, wallNow().ns).run();
    });
}

void InspectionStore::clearWebhook() {
    transaction([&] {
        sql::exec(db_, "DELETE FROM webhook");
        sql::exec(db_, "UPDATE webhook_events SET state = 'held' WHERE state = 'pending'");
    });
}

std::vector<WebhookEventRecord> InspectionStore::webhookEvents() const {
    std::vector<WebhookEventRecord> out;
    if (schemaVersion() < kWebhookSince) return out;
    sql::Stmt q(db_, std::string(kEventColumns) + "ORDER BY id");
    while (q.step()) out.push_back(readEvent(q));
    return out;
}

std::optional<WebhookEventRecord> InspectionStore::webhookEvent(Id id) const {
    if (schemaVersion() < kWebhookSince) return std::nullopt;
    sql::Stmt q(db_, std::string(kEventColumns) + "WHERE id = ?");
    q.bind(1, id);
    if (!q.step()) return std::nullopt;
    return readEvent(q);
}

std::optional<WebhookEventRecord> InspectionStore::nextDueWebhookEvent(Timestamp now) const {
    if (schemaVersion() < kWebhookSince) return std::nullopt;
    sql::Stmt q(db_, std::string(kEventColumns) +
                         "WHERE state = 'pending' AND next_attempt_ns <= ? AND lease_until_ns <= ? ORDER BY id LIMIT 1");
    q.bind(1, now.ns).bind(2, now.ns);
    if (!q.step()) return std::nullopt;
    return readEvent(q);
}

bool InspectionStore::claimWebhookEvent(const WebhookEventRecord& e, Timestamp lease_until, Timestamp retry_at) {
    sql::Stmt(db_, "UPDATE webhook_events SET attempts = attempts + 1, lease_until_ns = ?, next_attempt_ns = ? "
                   "WHERE id = ? AND state = 'pending' AND attempts = ? AND lease_until_ns = ?")
        .bind(1, lease_until.ns).bind(2, retry_at.ns).bind(3, e.id).bind(4, e.attempts).bind(5, e.lease_until.ns).run();
    return sqlite3_changes(db_) == 1;
}

void InspectionStore::webhookDelivered(Id id, int http_status, Timestamp at) {
    sql::Stmt(db_, "UPDATE webhook_events SET state = 'delivered', lease_until_ns = 0, last_status = ?, "
                   "last_error = '', delivered_at_ns = ? WHERE id = ?")
        .bind(1, http_status).bind(2, at.ns).bind(3, id).run();
}

void InspectionStore::webhookRetryLater(Id id, const std::string& error, std::optional<int> http_status,
                                        Timestamp retry_at) {
    sql::Stmt(db_, "UPDATE webhook_events SET lease_until_ns = 0, last_error = ?, last_status = ?, next_attempt_ns = ? "
                   "WHERE id = ? AND state = 'pending'")
        .bind(1, error).bind(2, http_status).bind(3, retry_at.ns).bind(4, id).run();
}

void InspectionStore::webhookFailed(Id id, const std::string& error, std::optional<int> http_status) {
    sql::Stmt(db_, "UPDATE webhook_events SET state = 'failed', lease_until_ns = 0, last_error = ?, last_status = ? "
                   "WHERE id = ? AND state = 'pending'")
        .bind(1, error).bind(2, http_status).bind(3, id).run();
}

void InspectionStore::webhookEventsDueNow(Timestamp now) {
    sql::Stmt(db_, "UPDATE webhook_events SET next_attempt_ns = ? WHERE state = 'pending' AND next_attempt_ns > ? "
                   "AND lease_until_ns <= ?")
        .bind(1, now.ns).bind(2, now.ns).bind(3, now.ns).run();
}

int InspectionStore::retryFailedWebhookEvents() {
    sql::Stmt(db_, "UPDATE webhook_events SET state = CASE WHEN EXISTS (SELECT 1 FROM webhook) THEN 'pending' "
                   "ELSE 'held' END, next_attempt_ns = ? WHERE state = 'failed'")
        .bind(1, wallNow().ns).run();
    return sqlite3_changes(db_);
}

WebhookCounts InspectionStore::webhookCounts() const {
    WebhookCounts c;
    if (schemaVersion() < kWebhookSince) return c;
    sql::Stmt q(db_, "SELECT state, COUNT(*) FROM webhook_events GROUP BY state");
    while (q.step()) {
        const int n = static_cast<int>(q.i64(1));
        switch (q.word<DeliveryState>(0)) {
            case DeliveryState::Held: c.held = n; break;
            case DeliveryState::Pending: c.pending = n; break;
            case DeliveryState::Delivered: c.delivered = n; break;
            case DeliveryState::Failed: c.failed = n; break;
        }
    }
    sql::Stmt err(db_, "SELECT last_error FROM webhook_events WHERE last_error <> '' AND state IN ('pending', 'failed') "
                       "ORDER BY id DESC LIMIT 1");
    if (err.step()) c.last_error = err.text(0);
    sql::Stmt last(db_, "SELECT MAX(delivered_at_ns) FROM webhook_events WHERE state = 'delivered'");
    if (last.step() && !last.isNull(0)) c.last_delivered = Timestamp{last.i64(0)};
    sql::Stmt next(db_, "SELECT MIN(MAX(next_attempt_ns, lease_until_ns)) FROM webhook_events WHERE state = 'pending'");
    if (next.step() && !next.isNull(0)) c.next_attempt = Timestamp{next.i64(0)};
    return c;
}

}  // namespace sitewalk::core
