#include "core/store/site_store.hpp"

#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <iterator>
#include <nlohmann/json.hpp>

#include "core/store/sqlite_util.hpp"
#include "core/store/store_rows.hpp"

namespace sitewalk::core {

namespace fs = std::filesystem;
using K = StoreError::Kind;

namespace {

// Version 1: sites, their zones, routes and visits, the hazard register and the audit log.
// Sites are never deleted here, so the register keeps its history; a visit names its
// inspection by uuid (the folder may move) and by the folder it was in.
constexpr const char* kSitesV1 = R"SQL(
CREATE TABLE sites (
  id INTEGER PRIMARY KEY AUTOINCREMENT, uuid TEXT NOT NULL UNIQUE,
  name TEXT NOT NULL UNIQUE COLLATE NOCASE, created_at_ns INTEGER NOT NULL,
  policy_file TEXT NOT NULL DEFAULT '', map_inspection_uuid TEXT NOT NULL DEFAULT '',
  map_saved_at_ns INTEGER NOT NULL DEFAULT 0);
CREATE TABLE site_zones (
  id INTEGER PRIMARY KEY, site_id INTEGER NOT NULL REFERENCES sites(id), name TEXT NOT NULL,
  polygon_json TEXT NOT NULL, UNIQUE (site_id, name));
CREATE TABLE site_routes (
  id INTEGER PRIMARY KEY, site_id INTEGER NOT NULL REFERENCES sites(id), name TEXT NOT NULL,
  mission_json TEXT NOT NULL, UNIQUE (site_id, name));
CREATE TABLE site_visits (
  id INTEGER PRIMARY KEY AUTOINCREMENT, site_id INTEGER NOT NULL REFERENCES sites(id),
  inspection_uuid TEXT NOT NULL UNIQUE, inspection_dir TEXT NOT NULL, started_at_ns INTEGER NOT NULL,
  frame TEXT NOT NULL CHECK (frame IN ('site', 'own')), note TEXT NOT NULL DEFAULT '',
  registered INTEGER NOT NULL DEFAULT 0);
CREATE INDEX site_visits_by_site ON site_visits(site_id, started_at_ns);
CREATE TABLE register_entries (
  id INTEGER PRIMARY KEY AUTOINCREMENT, site_id INTEGER NOT NULL REFERENCES sites(id),
  category TEXT NOT NULL, clause_id TEXT NOT NULL DEFAULT '', title TEXT NOT NULL DEFAULT '',
  px REAL NOT NULL, py REAL NOT NULL, pz REAL NOT NULL,
  first_visit_id INTEGER NOT NULL REFERENCES site_visits(id),
  last_seen_visit_id INTEGER NOT NULL REFERENCES site_visits(id),
  visits_seen INTEGER NOT NULL DEFAULT 1 CHECK (visits_seen >= 1),
  state TEXT NOT NULL CHECK (state IN ('new', 'seen_again', 'not_seen', 'not_covered')),
  state_visit_id INTEGER NOT NULL REFERENCES site_visits(id),
  decision TEXT NOT NULL DEFAULT '' CHECK (decision IN ('', 'resolved', 'false_alarm')),
  decided_by TEXT NOT NULL DEFAULT '', decided_at_ns INTEGER NOT NULL DEFAULT 0);
CREATE INDEX register_by_site ON register_entries(site_id);
CREATE TABLE register_observations (
  entry_id INTEGER NOT NULL REFERENCES register_entries(id),
  visit_id INTEGER NOT NULL REFERENCES site_visits(id),
  state TEXT NOT NULL CHECK (state IN ('new', 'seen_again', 'not_seen', 'not_covered')),
  finding_id INTEGER, suppressed INTEGER NOT NULL DEFAULT 0,
  PRIMARY KEY (entry_id, visit_id));
CREATE INDEX observations_by_visit ON register_observations(visit_id);
CREATE TABLE audit_log (
  id INTEGER PRIMARY KEY AUTOINCREMENT, entity TEXT NOT NULL, entity_id INTEGER NOT NULL,
  field TEXT NOT NULL, old_value TEXT NOT NULL, new_value TEXT NOT NULL, who TEXT NOT NULL,
  at_ns INTEGER NOT NULL);
)SQL";

// Version 2: patrols (a route run on a schedule) and the log of every run due, ran or skipped.
// A schedule is data (minutes, weekday masks, a battery threshold); the words are the reader's.
constexpr const char* kSitesV2 = R"SQL(
CREATE TABLE site_patrols (
  id INTEGER PRIMARY KEY AUTOINCREMENT, site_id INTEGER NOT NULL REFERENCES sites(id),
  name TEXT NOT NULL, route_id INTEGER NOT NULL REFERENCES site_routes(id),
  every_minutes INTEGER NOT NULL CHECK (every_minutes BETWEEN 1 AND 1440),
  windows_json TEXT NOT NULL, min_battery_percent REAL NOT NULL DEFAULT 0,
  enabled INTEGER NOT NULL DEFAULT 1, created_at_ns INTEGER NOT NULL, UNIQUE (site_id, name));
CREATE TABLE patrol_runs (
  id INTEGER PRIMARY KEY AUTOINCREMENT, patrol_id INTEGER NOT NULL REFERENCES site_patrols(id),
  due_at_s INTEGER NOT NULL, clock TEXT NOT NULL CHECK (clock IN ('wall', 'simulated')),
  outcome TEXT NOT NULL CHECK (outcome IN ('ran', 'failed', 'skipped_busy', 'skipped_lost', 'skipped_battery')),
  visit_id INTEGER REFERENCES site_visits(id), battery_percent REAL, recorded_at_ns INTEGER NOT NULL);
CREATE INDEX patrol_runs_by_patrol ON patrol_runs(patrol_id, due_at_s);
)SQL";

constexpr const char* const kSiteMigrations[] = {kSitesV1, kSitesV2};
static_assert(std::size(kSiteMigrations) == SiteStore::kSchemaVersion);

int pragmaInt(sqlite3* db, const char* pragma) {
    sql::Stmt q(db, std::string("PRAGMA ") + pragma);
    return q.step() ? static_cast<int>(q.i64(0)) : 0;
}

void migrateSites(sqlite3* db, int from, int to) {
    sql::exec(db, "BEGIN IMMEDIATE");
    try {
        for (int v = from; v < to; ++v) sql::exec(db, kSiteMigrations[v]);
        sql::exec(db, ("PRAGMA user_version = " + std::to_string(to)).c_str());
        sql::exec(db, ("PRAGMA application_id = " + std::to_string(SiteStore::kApplicationId)).c_str());
        sql::exec(db, "COMMIT");
    } catch (...) {
        sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
        throw;
    }
}

std::string polygonJson(const std::vector<Eigen::Vector2d>& poly) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& p : poly) a.push_back({p.x(), p.y()});
    return a.dump();
}

std::vector<Eigen::Vector2d> polygonFromJson(const std::string& text) {
    std::vector<Eigen::Vector2d> out;
    const auto j = nlohmann::json::parse(text, nullptr, false);
    if (!j.is_array()) throw StoreError(K::Corrupt, "A zone of the site store has no readable polygon.");
    for (const auto& p : j)
        if (p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number())
            out.emplace_back(p[0].get<double>(), p[1].get<double>());
    return out;
}

void checkName(const std::string& name, const char* what) {
    const bool control = std::any_of(name.begin(), name.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; });
    if (name.empty() || name.size() > 120 || control || name.find_first_not_of(' ') == std::string::npos)
        throw StoreError(K::Invalid, std::string("A ") + what + " name is 1 to 120 characters, not only spaces, without line breaks or tabs.");
}

const char* const kEntryColumns =
    "id, site_id, category, clause_id, title, px, py, pz, first_visit_id, last_seen_visit_id, visits_seen, state, "
    "state_visit_id, decision, decided_by, decided_at_ns, "
    "(SELECT started_at_ns FROM site_visits v WHERE v.id = register_entries.first_visit_id)";

RegisterEntry readEntry(const sql::Stmt& q) {
    RegisterEntry e;
    e.id = q.i64(0);
    e.site_id = q.i64(1);
    e.category = q.text(2);
    e.clause_id = q.text(3);
    e.title = q.text(4);
    e.position = {q.f64(5), q.f64(6), q.f64(7)};
    e.first_visit_id = q.i64(8);
    e.last_seen_visit_id = q.i64(9);
    e.visits_seen = static_cast<int>(q.i64(10));
    const auto state = registerStateFromString(q.text(11));
    const auto decision = registerDecisionFromString(q.text(13));
    if (!state || !decision) throw StoreError(K::Corrupt, "The site store holds a register entry in an unknown state.");
    e.state = *state;
    e.state_visit_id = q.i64(12);
    e.decision = *decision;
    e.decided_by = q.text(14);
    e.decided_at = {q.i64(15)};
    e.first_seen = {q.isNull(16) ? 0 : q.i64(16)};
    return e;
}

const char* const kSiteColumns = "id, uuid, name, created_at_ns, policy_file, map_inspection_uuid, map_saved_at_ns";

SiteRecord readSite(const sql::Stmt& q) {
    return SiteRecord{q.i64(0), q.text(1), q.text(2), {q.i64(3)}, q.text(4), q.text(5), {q.i64(6)}};
}

const char* const kVisitColumns =
    "id, site_id, inspection_uuid, inspection_dir, started_at_ns, frame, note, registered";

SiteVisit readVisit(const sql::Stmt& q) {
    return SiteVisit{q.i64(0), q.i64(1), q.text(2), q.text(3), {q.i64(4)}, q.text(5) == "site", q.text(6), q.i64(7) != 0};
}

std::string windowsJson(const std::vector<PatrolWindow>& windows) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& w : windows) a.push_back({{"days", w.days}, {"from", w.from_minute}, {"to", w.to_minute}});
    return a.dump();
}

std::vector<PatrolWindow> windowsFromJson(const std::string& text) {
    const auto j = nlohmann::json::parse(text, nullptr, false);
    if (!j.is_array()) throw StoreError(K::Corrupt, "A patrol of the site store has no readable windows.");
    std::vector<PatrolWindow> out;
    for (const auto& w : j) {
        if (!w.is_object() || !w.value("days", nlohmann::json()).is_number_unsigned() || !w.value("from", nlohmann::json()).is_number_integer() ||
            !w.value("to", nlohmann::json()).is_number_integer())
            throw StoreError(K::Corrupt, "A patrol of the site store has a window it cannot read.");
        out.push_back({w["days"].get<unsigned>(), w["from"].get<int>(), w["to"].get<int>()});
    }
    return out;
}

const char* const kPatrolColumns =
    "p.id, p.site_id, p.name, p.route_id, r.name, p.every_minutes, p.windows_json, p.min_battery_percent, p.enabled, "
    "p.created_at_ns FROM site_patrols p JOIN site_routes r ON r.id = p.route_id";

SitePatrol readPatrol(const sql::Stmt& q) {
    SitePatrol p;
    p.id = q.i64(0);
    p.site_id = q.i64(1);
    p.name = q.text(2);
    p.route_id = q.i64(3);
    p.route_name = q.text(4);
    p.schedule.every_minutes = static_cast<int>(q.i64(5));
    p.schedule.windows = windowsFromJson(q.text(6));
    p.schedule.min_battery_percent = q.f64(7);
    p.enabled = q.i64(8) != 0;
    p.created_at = {q.i64(9)};
    return p;
}

}  // namespace

const char* toString(RegisterState s) {
    switch (s) {
        case RegisterState::New: return "new";
        case RegisterState::SeenAgain: return "seen_again";
        case RegisterState::NotSeen: return "not_seen";
        case RegisterState::NotCovered: return "not_covered";
    }
    return "new";
}

std::optional<RegisterState> registerStateFromString(const std::string& s) {
    for (auto v : {RegisterState::New, RegisterState::SeenAgain, RegisterState::NotSeen, RegisterState::NotCovered})
        if (s == toString(v)) return v;
    return std::nullopt;
}

const char* toString(RegisterDecision d) {
    switch (d) {
        case RegisterDecision::None: return "";
        case RegisterDecision::Resolved: return "resolved";
        case RegisterDecision::FalseAlarm: return "false_alarm";
    }
    return "";
}

std::optional<RegisterDecision> registerDecisionFromString(const std::string& s) {
    for (auto v : {RegisterDecision::None, RegisterDecision::Resolved, RegisterDecision::FalseAlarm})
        if (s == toString(v)) return v;
    return std::nullopt;
}

SiteStore::SiteStore(fs::path root, sqlite3* db) : root_(std::move(root)), db_(db) {}

SiteStore::~SiteStore() { sqlite3_close_v2(db_); }

std::unique_ptr<SiteStore> SiteStore::open(const fs::path& root) {
    std::error_code ec;
    fs::create_directories(root, ec);
    if (ec || ::access(root.c_str(), W_OK) != 0)
        throw StoreError(K::ReadOnly, "Cannot keep sites in " + root.string() + " (" +
                                          (ec ? ec.message() : std::string("read-only")) + "). Choose a folder you can write to.");
    const fs::path file = root / kDatabaseName;
    sqlite3* db = nullptr;
    const int rc = sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX, nullptr);
    if (rc != SQLITE_OK) {
        const std::string msg = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
        sqlite3_close(db);
        throw StoreError(K::Io, "Could not open the site store " + file.string() + ": " + msg);
    }
    std::unique_ptr<SiteStore> store(new SiteStore(root, db));
    sqlite3_extended_result_codes(db, 1);
    sqlite3_busy_timeout(db, 5000);
    int app_id = 0, version = 0;
    try {
        app_id = pragmaInt(db, "application_id");
        version = pragmaInt(db, "user_version");
    } catch (const StoreError&) {
        throw StoreError(K::Corrupt, file.string() + " is not a SiteWalk site store (it is not SQLite or is damaged). "
                                                     "Move it away to start a new one. Nothing was changed.");
    }
    {
        sql::Stmt q(db, "SELECT COUNT(*) FROM sqlite_master");
        const bool empty = q.step() && q.i64(0) == 0;
        if (!empty && app_id != kApplicationId)
            throw StoreError(K::NotAnInspection, file.string() + " is a database of another program, not SiteWalk's "
                                                                 "sites. Nothing was changed.");
    }
    if (version > kSchemaVersion)
        throw StoreError(K::NewerSchema, "The site store was written by a newer SiteWalk (schema " + std::to_string(version) +
                                             "; this version reads up to " + std::to_string(kSchemaVersion) +
                                             "). Update SiteWalk to use it. Nothing was changed.");
    {
        sql::Stmt wal(db, "PRAGMA journal_mode=WAL");
        wal.step();
        if (wal.text(0) != "wal") throw StoreError(K::Io, "The sites folder does not support SQLite's WAL journal.");
    }
    sql::exec(db, "PRAGMA synchronous=NORMAL");
    sql::exec(db, "PRAGMA foreign_keys=ON");
    if (version < kSchemaVersion) {
        if (version > 0) {  // keep the old store beside the new one before upgrading it
            const fs::path backup = root / (std::string(kDatabaseName) + ".v" + std::to_string(version) + ".bak");
            if (!fs::exists(backup, ec)) sql::Stmt(db, "VACUUM INTO ?").bind(1, backup.string()).run();
        }
        migrateSites(db, version, kSchemaVersion);
    }
    return store;
}

template <class Fn>
void SiteStore::transaction(Fn&& fn) {
    sql::exec(db_, "BEGIN IMMEDIATE");
    try {
        fn();
    } catch (...) {
        sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
        throw;
    }
    sql::exec(db_, "COMMIT");
}

int SiteStore::schemaVersion() const { return pragmaInt(db_, "user_version"); }

std::string SiteStore::integrityCheck() const {
    sql::Stmt q(db_, "PRAGMA integrity_check");
    std::string out;
    while (q.step()) out += (out.empty() ? "" : "; ") + q.text(0);
    return out;
}

void SiteStore::logEdit(const std::string& entity, Id entity_id, const std::string& field, const std::string& old_value,
                        const std::string& new_value, const std::string& who) {
    sql::Stmt(db_, "INSERT INTO audit_log (entity, entity_id, field, old_value, new_value, who, at_ns) VALUES (?, ?, ?, ?, ?, ?, ?)")
        .bind(1, entity).bind(2, entity_id).bind(3, field).bind(4, old_value).bind(5, new_value).bind(6, who)
        .bind(7, wallNow().ns).run();
}

SiteRecord SiteStore::createSite(const std::string& name, const std::string& policy_file) {
    checkName(name, "site");
    if (site(name)) throw StoreError(K::Invalid, "There is already a site named \"" + name + "\". Choose another name.");
    SiteRecord s;
    s.uuid = rows::newUuid();
    s.name = name;
    s.created_at = wallNow();
    s.policy_file = policy_file;
    sql::Stmt(db_, "INSERT INTO sites (uuid, name, created_at_ns, policy_file) VALUES (?, ?, ?, ?)")
        .bind(1, s.uuid).bind(2, s.name).bind(3, s.created_at.ns).bind(4, s.policy_file).run();
    s.id = sqlite3_last_insert_rowid(db_);
    return s;
}

std::optional<SiteRecord> SiteStore::site(const std::string& name) const {
    sql::Stmt q(db_, std::string("SELECT ") + kSiteColumns + " FROM sites WHERE name = ?");
    q.bind(1, name);
    if (!q.step()) return std::nullopt;
    return readSite(q);
}

std::optional<SiteRecord> SiteStore::siteById(Id id) const {
    sql::Stmt q(db_, std::string("SELECT ") + kSiteColumns + " FROM sites WHERE id = ?");
    q.bind(1, id);
    if (!q.step()) return std::nullopt;
    return readSite(q);
}

std::vector<SiteRecord> SiteStore::sites() const {
    sql::Stmt q(db_, std::string("SELECT ") + kSiteColumns + " FROM sites ORDER BY name");
    std::vector<SiteRecord> out;
    while (q.step()) out.push_back(readSite(q));
    return out;
}

fs::path SiteStore::mapDir(const SiteRecord& site) const { return root_ / site.uuid / "map"; }

void SiteStore::saveSiteMap(Id site_id, const fs::path& maps_dir, const std::string& inspection_uuid) {
    const auto s = siteById(site_id);
    if (!s) throw StoreError(K::Invalid, "There is no such site.");
    std::error_code ec;
    if (!fs::is_directory(maps_dir, ec) || !fs::is_regular_file(maps_dir / "map.pcd", ec))
        throw StoreError(K::Invalid, "The inspection has no saved SLAM map (" + (maps_dir / "map.pcd").string() +
                                         " is missing), so the site cannot keep it.");
    const fs::path final_dir = mapDir(*s);
    const fs::path partial = final_dir.parent_path() / "map.partial";
    const fs::path old = final_dir.parent_path() / "map.old";
    fs::remove_all(partial, ec);
    fs::create_directories(partial, ec);
    if (ec) throw StoreError(K::Io, "Cannot write the site's map into " + partial.string() + ": " + ec.message());
    for (const auto& e : fs::directory_iterator(maps_dir, ec)) {
        if (!e.is_regular_file()) continue;
        fs::copy_file(e.path(), partial / e.path().filename(), fs::copy_options::overwrite_existing, ec);
        if (ec) {
            fs::remove_all(partial);
            throw StoreError(K::Io, "Cannot copy " + e.path().string() + " into the site's map: " + ec.message());
        }
    }
    // The map before stays whole until the new one is complete: a crash leaves one or the other.
    fs::remove_all(old, ec);
    if (fs::exists(final_dir)) fs::rename(final_dir, old, ec);
    fs::rename(partial, final_dir, ec);
    if (ec) throw StoreError(K::Io, "Cannot put the site's new map in place: " + ec.message());
    fs::remove_all(old, ec);
    sql::Stmt(db_, "UPDATE sites SET map_inspection_uuid = ?, map_saved_at_ns = ? WHERE id = ?")
        .bind(1, inspection_uuid).bind(2, wallNow().ns).bind(3, site_id).run();
}

void SiteStore::setPolicyFile(Id site_id, const std::string& policy_file, const std::string& who) {
    const auto s = siteById(site_id);
    if (!s) throw StoreError(K::Invalid, "There is no such site.");
    transaction([&] {
        sql::Stmt(db_, "UPDATE sites SET policy_file = ? WHERE id = ?").bind(1, policy_file).bind(2, site_id).run();
        logEdit("site", site_id, "policy_file", s->policy_file, policy_file, who);
    });
}

Id SiteStore::addZone(Id site_id, const SiteZone& zone) {
    checkName(zone.name, "zone");
    if (zone.polygon.size() < 3) throw StoreError(K::Invalid, "A zone needs a polygon of at least 3 corners.");
    for (const auto& p : zone.polygon)
        if (!p.allFinite()) throw StoreError(K::Invalid, "A zone's corners must be numbers (metres on the floor plan).");
    sql::Stmt(db_, "INSERT INTO site_zones (site_id, name, polygon_json) VALUES (?, ?, ?)")
        .bind(1, site_id).bind(2, zone.name).bind(3, polygonJson(zone.polygon)).run();
    return sqlite3_last_insert_rowid(db_);
}

std::vector<SiteZone> SiteStore::zones(Id site_id) const {
    sql::Stmt q(db_, "SELECT id, name, polygon_json FROM site_zones WHERE site_id = ? ORDER BY name");
    q.bind(1, site_id);
    std::vector<SiteZone> out;
    while (q.step()) out.push_back({q.i64(0), q.text(1), polygonFromJson(q.text(2))});
    return out;
}

Id SiteStore::addRoute(Id site_id, const SiteRoute& route) {
    checkName(route.name, "route");
    sql::Stmt(db_, "INSERT INTO site_routes (site_id, name, mission_json) VALUES (?, ?, ?)")
        .bind(1, site_id).bind(2, route.name).bind(3, route.mission_json).run();
    return sqlite3_last_insert_rowid(db_);
}

std::vector<SiteRoute> SiteStore::routes(Id site_id) const {
    sql::Stmt q(db_, "SELECT id, name, mission_json FROM site_routes WHERE site_id = ? ORDER BY name");
    q.bind(1, site_id);
    std::vector<SiteRoute> out;
    while (q.step()) out.push_back({q.i64(0), q.text(1), q.text(2)});
    return out;
}

Id SiteStore::addVisit(const SiteVisit& v) {
    if (visitOfInspection(v.inspection_uuid))
        throw StoreError(K::Invalid, "This inspection is already a visit of a site.");
    sql::Stmt(db_, "INSERT INTO site_visits (site_id, inspection_uuid, inspection_dir, started_at_ns, frame, note) "
                   "VALUES (?, ?, ?, ?, ?, ?)")
        .bind(1, v.site_id).bind(2, v.inspection_uuid).bind(3, v.inspection_dir).bind(4, v.started_at.ns)
        .bind(5, v.frame_is_site ? "site" : "own").bind(6, v.note).run();
    return sqlite3_last_insert_rowid(db_);
}

std::vector<SiteVisit> SiteStore::visits(Id site_id) const {
    sql::Stmt q(db_, std::string("SELECT ") + kVisitColumns + " FROM site_visits WHERE site_id = ? ORDER BY id");
    q.bind(1, site_id);
    std::vector<SiteVisit> out;
    while (q.step()) out.push_back(readVisit(q));
    return out;
}

std::optional<SiteVisit> SiteStore::visit(Id visit_id) const {
    sql::Stmt q(db_, std::string("SELECT ") + kVisitColumns + " FROM site_visits WHERE id = ?");
    q.bind(1, visit_id);
    if (!q.step()) return std::nullopt;
    return readVisit(q);
}

std::optional<SiteVisit> SiteStore::visitOfInspection(const std::string& uuid) const {
    sql::Stmt q(db_, std::string("SELECT ") + kVisitColumns + " FROM site_visits WHERE inspection_uuid = ?");
    q.bind(1, uuid);
    if (!q.step()) return std::nullopt;
    return readVisit(q);
}

std::vector<RegisterEntry> SiteStore::registerEntries(Id site_id) const {
    sql::Stmt q(db_, std::string("SELECT ") + kEntryColumns + " FROM register_entries WHERE site_id = ? ORDER BY id");
    q.bind(1, site_id);
    std::vector<RegisterEntry> out;
    while (q.step()) out.push_back(readEntry(q));
    return out;
}

std::optional<RegisterEntry> SiteStore::registerEntry(Id entry_id) const {
    sql::Stmt q(db_, std::string("SELECT ") + kEntryColumns + " FROM register_entries WHERE id = ?");
    q.bind(1, entry_id);
    if (!q.step()) return std::nullopt;
    return readEntry(q);
}

namespace {
std::vector<RegisterObservation> readObservations(sql::Stmt& q) {
    std::vector<RegisterObservation> out;
    while (q.step()) {
        RegisterObservation o;
        o.entry_id = q.i64(0);
        o.visit_id = q.i64(1);
        const auto s = registerStateFromString(q.text(2));
        if (!s) throw StoreError(K::Corrupt, "The site store holds an observation in an unknown state.");
        o.state = *s;
        o.finding_id = q.optI64(3);
        o.suppressed = q.i64(4) != 0;
        out.push_back(o);
    }
    return out;
}
}  // namespace

std::vector<RegisterObservation> SiteStore::observations(Id entry_id) const {
    sql::Stmt q(db_, "SELECT entry_id, visit_id, state, finding_id, suppressed FROM register_observations "
                     "WHERE entry_id = ? ORDER BY visit_id");
    q.bind(1, entry_id);
    return readObservations(q);
}

std::vector<RegisterObservation> SiteStore::visitObservations(Id visit_id) const {
    sql::Stmt q(db_, "SELECT entry_id, visit_id, state, finding_id, suppressed FROM register_observations "
                     "WHERE visit_id = ? ORDER BY entry_id");
    q.bind(1, visit_id);
    return readObservations(q);
}

void SiteStore::applyRegister(Id visit_id, const std::vector<NewEntry>& created, const std::vector<EntryUpdate>& updates) {
    const auto v = visit(visit_id);
    if (!v) throw StoreError(K::Invalid, "There is no such visit.");
    if (v->registered) throw StoreError(K::Invalid, "This visit's findings are already in the site's register.");
    if (!v->frame_is_site)
        throw StoreError(K::Invalid, "This visit is not in the site's frame (it did not localize on the site's map), "
                                     "so its findings cannot be compared with the register.");
    transaction([&] {
        sql::Stmt obs(db_, "INSERT INTO register_observations (entry_id, visit_id, state, finding_id, suppressed) "
                           "VALUES (?, ?, ?, ?, ?)");
        for (const NewEntry& n : created) {
            const RegisterEntry& e = n.entry;
            sql::Stmt(db_, "INSERT INTO register_entries (site_id, category, clause_id, title, px, py, pz, first_visit_id, "
                           "last_seen_visit_id, visits_seen, state, state_visit_id) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, 1, 'new', ?)")
                .bind(1, v->site_id).bind(2, e.category).bind(3, e.clause_id).bind(4, e.title).bind(5, e.position.x())
                .bind(6, e.position.y()).bind(7, e.position.z()).bind(8, visit_id).bind(9, visit_id).bind(10, visit_id).run();
            obs.bind(1, static_cast<Id>(sqlite3_last_insert_rowid(db_))).bind(2, visit_id).bind(3, "new").bind(4, n.finding_id).bind(5, 0);
            obs.run();
            obs.reset();
        }
        for (const EntryUpdate& u : updates) {
            const auto e = registerEntry(u.entry_id);
            if (!e || e->site_id != v->site_id) throw StoreError(K::Invalid, "A register update names an entry of another site.");
            const bool seen = u.state == RegisterState::SeenAgain;
            sql::Stmt(db_, "UPDATE register_entries SET state = ?, state_visit_id = ?, "
                           "visits_seen = visits_seen + ?, last_seen_visit_id = CASE WHEN ? THEN ? ELSE last_seen_visit_id END, "
                           "title = CASE WHEN ? <> '' THEN ? ELSE title END WHERE id = ?")
                .bind(1, toString(u.state)).bind(2, visit_id).bind(3, seen ? 1 : 0).bind(4, seen ? 1 : 0).bind(5, visit_id)
                .bind(6, u.title).bind(7, u.title).bind(8, u.entry_id).run();
            obs.bind(1, u.entry_id).bind(2, visit_id).bind(3, toString(u.state)).bind(4, u.finding_id).bind(5, u.suppressed ? 1 : 0);
            obs.run();
            obs.reset();
        }
        sql::Stmt(db_, "UPDATE site_visits SET registered = 1 WHERE id = ?").bind(1, visit_id).run();
    });
}

Id SiteStore::addPatrol(const SitePatrol& patrol) {
    checkName(patrol.name, "patrol");
    if (!siteById(patrol.site_id)) throw StoreError(K::Invalid, "There is no such site.");
    {
        sql::Stmt q(db_, "SELECT 1 FROM site_routes WHERE id = ? AND site_id = ?");
        q.bind(1, patrol.route_id).bind(2, patrol.site_id);
        if (!q.step()) throw StoreError(K::Invalid, "A patrol runs one of its own site's routes.");
    }
    if (const std::string problem = scheduleProblem(patrol.schedule); !problem.empty())
        throw StoreError(K::Invalid, "The patrol's schedule cannot run: " + problem + ".");
    if (this->patrol(patrol.site_id, patrol.name))
        throw StoreError(K::Invalid, "The site already has a patrol named \"" + patrol.name + "\". Choose another name.");
    sql::Stmt(db_, "INSERT INTO site_patrols (site_id, name, route_id, every_minutes, windows_json, min_battery_percent, "
                   "enabled, created_at_ns) VALUES (?, ?, ?, ?, ?, ?, ?, ?)")
        .bind(1, patrol.site_id).bind(2, patrol.name).bind(3, patrol.route_id).bind(4, patrol.schedule.every_minutes)
        .bind(5, windowsJson(patrol.schedule.windows)).bind(6, patrol.schedule.min_battery_percent)
        .bind(7, patrol.enabled ? 1 : 0).bind(8, wallNow().ns).run();
    return sqlite3_last_insert_rowid(db_);
}

std::vector<SitePatrol> SiteStore::patrols(Id site_id) const {
    sql::Stmt q(db_, std::string("SELECT ") + kPatrolColumns + " WHERE p.site_id = ? ORDER BY p.name");
    q.bind(1, site_id);
    std::vector<SitePatrol> out;
    while (q.step()) out.push_back(readPatrol(q));
    return out;
}

std::optional<SitePatrol> SiteStore::patrol(Id site_id, const std::string& name) const {
    sql::Stmt q(db_, std::string("SELECT ") + kPatrolColumns + " WHERE p.site_id = ? AND p.name = ?");
    q.bind(1, site_id).bind(2, name);
    if (!q.step()) return std::nullopt;
    return readPatrol(q);
}

Id SiteStore::addPatrolRun(const PatrolRun& run) {
    if (run.visit_id && !visit(*run.visit_id)) throw StoreError(K::Invalid, "A patrol run names a visit the site store does not have.");
    sql::Stmt(db_, "INSERT INTO patrol_runs (patrol_id, due_at_s, clock, outcome, visit_id, battery_percent, recorded_at_ns) "
                   "VALUES (?, ?, ?, ?, ?, ?, ?)")
        .bind(1, run.patrol_id).bind(2, static_cast<std::int64_t>(run.due_at)).bind(3, run.simulated_clock ? "simulated" : "wall")
        .bind(4, toString(run.outcome)).bind(5, run.visit_id).bind(6, run.battery_percent).bind(7, wallNow().ns).run();
    return sqlite3_last_insert_rowid(db_);
}

std::vector<PatrolRun> SiteStore::patrolRuns(Id patrol_id) const {
    sql::Stmt q(db_, "SELECT id, patrol_id, due_at_s, clock, outcome, visit_id, battery_percent, recorded_at_ns "
                     "FROM patrol_runs WHERE patrol_id = ? ORDER BY id");
    q.bind(1, patrol_id);
    std::vector<PatrolRun> out;
    while (q.step()) {
        PatrolRun r;
        r.id = q.i64(0);
        r.patrol_id = q.i64(1);
        r.due_at = q.i64(2);
        r.simulated_clock = q.text(3) == "simulated";
        const auto outcome = patrolOutcomeFromString(q.text(4));
        if (!outcome) throw StoreError(K::Corrupt, "The site store holds a patrol run with an unknown outcome.");
        r.outcome = *outcome;
        r.visit_id = q.optI64(5);
        if (!q.isNull(6)) r.battery_percent = q.f64(6);
        r.recorded_at = {q.i64(7)};
        out.push_back(r);
    }
    return out;
}

void SiteStore::decide(Id entry_id, RegisterDecision decision, const std::string& who) {
    const auto e = registerEntry(entry_id);
    if (!e) throw StoreError(K::Invalid, "The site's register has no hazard " + std::to_string(entry_id) + ".");
    if (who.empty()) throw StoreError(K::Invalid, "Say who decides (the inspector's name).");
    if (e->decision == decision) return;
    transaction([&] {
        sql::Stmt(db_, "UPDATE register_entries SET decision = ?, decided_by = ?, decided_at_ns = ? WHERE id = ?")
            .bind(1, toString(decision)).bind(2, who).bind(3, wallNow().ns).bind(4, entry_id).run();
        logEdit("register_entry", entry_id, "decision", toString(e->decision), toString(decision), who);
    });
}

std::vector<SiteAuditEntry> SiteStore::auditLog() const {
    sql::Stmt q(db_, "SELECT id, entity, entity_id, field, old_value, new_value, who, at_ns FROM audit_log ORDER BY id");
    std::vector<SiteAuditEntry> out;
    while (q.step()) out.push_back({q.i64(0), q.text(1), q.i64(2), q.text(3), q.text(4), q.text(5), q.text(6), {q.i64(7)}});
    return out;
}

}  // namespace sitewalk::core
