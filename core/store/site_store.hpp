#pragma once
// The sites a user walks again and again, in one SQLite file of their own (sites.sqlite in the
// sites folder, beside one folder per site holding its saved map): each site's name, policy
// file, saved SLAM map, routes, named zones, its visits (inspections, which stay in their own
// folders) and its hazard register, with an audit log of the inspector's decisions. The same
// care as an inspection: WAL, foreign keys, a versioned schema migrated forward in one
// transaction (with a backup first), every change of several rows in one transaction, files
// written beside their final place and renamed into it.
//
// Threads: one thread at a time uses a SiteStore; others open their own on the same folder.
#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/schedule/patrol_schedule.hpp"
#include "core/store/records.hpp"
#include "core/store/store_error.hpp"

struct sqlite3;

namespace sitewalk::core {

struct SiteRecord {
    Id id = 0;
    std::string uuid;
    std::string name;               // unique, as the user typed it ("Tower 3, level 2")
    Timestamp created_at;
    std::string policy_file;        // the site's policy (a path the user gave; "" = the default)
    std::string map_inspection_uuid;  // the visit whose SLAM map is the site's ("" = no map yet)
    Timestamp map_saved_at;
};

// A named area on the floor plan, in the site's map frame (x, y in metres).
struct SiteZone {
    Id id = 0;
    std::string name;               // "Level 2 east bay"
    std::vector<Eigen::Vector2d> polygon;  // at least 3 corners
};

struct SiteRoute {
    Id id = 0;
    std::string name;
    std::string mission_json;       // core/nav/mission_json.hpp's format
};

struct SiteVisit {
    Id id = 0;
    Id site_id = 0;
    std::string inspection_uuid;
    std::string inspection_dir;     // where the inspection folder was when it was recorded
    Timestamp started_at;
    bool frame_is_site = false;     // its poses are in the site's frame (localized on its map)
    std::string note;               // why not, when not
    bool registered = false;        // its findings were matched to the register
};

// A route run on a schedule (core/schedule/patrol_schedule.hpp), in the computer's local time.
struct SitePatrol {
    Id id = 0;
    Id site_id = 0;
    std::string name;               // unique within the site
    Id route_id = 0;                // one of the site's routes
    std::string route_name;         // read back with it
    PatrolSchedule schedule;
    bool enabled = true;
    Timestamp created_at;
};

// One run that fell due: it ran (a visit), failed, or was skipped, and why.
struct PatrolRun {
    Id id = 0;
    Id patrol_id = 0;
    EpochSeconds due_at = 0;
    bool simulated_clock = false;   // due on the simulator's clock (sitewalk-cli patrol), not the wall's
    PatrolOutcome outcome = PatrolOutcome::Ran;
    std::optional<Id> visit_id;     // ran (and failed, when the walk was recorded)
    std::optional<double> battery_percent;  // when it fell due, when known
    Timestamp recorded_at;
};

// Where a register entry stands after a visit (hazard_register.hpp decides it).
enum class RegisterState { New, SeenAgain, NotSeen, NotCovered };
const char* toString(RegisterState s);  // "new", "seen_again", "not_seen", "not_covered"
std::optional<RegisterState> registerStateFromString(const std::string& s);
enum class RegisterDecision { None, Resolved, FalseAlarm };
const char* toString(RegisterDecision d);  // "", "resolved", "false_alarm"
std::optional<RegisterDecision> registerDecisionFromString(const std::string& s);

// One hazard of the site's register: one place, one category, seen on one or more visits.
struct RegisterEntry {
    Id id = 0;
    Id site_id = 0;
    std::string category;           // a HazardCategory's word
    std::string clause_id;          // the clause its first finding cited first ("" none)
    std::string title;              // the newest finding's title
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  // site map frame
    Id first_visit_id = 0;
    Timestamp first_seen;           // the first visit's start
    Id last_seen_visit_id = 0;
    int visits_seen = 0;
    RegisterState state = RegisterState::New;  // after the newest visit that registered
    Id state_visit_id = 0;
    RegisterDecision decision = RegisterDecision::None;
    std::string decided_by;
    Timestamp decided_at;
};

// What one visit said of one entry.
struct RegisterObservation {
    Id entry_id = 0;
    Id visit_id = 0;
    RegisterState state = RegisterState::New;
    std::optional<Id> finding_id;   // the visit's finding that saw it (new, seen again)
    bool suppressed = false;        // seen, but an inspector called it a false alarm
};

// One change an inspector made in the site store.
struct SiteAuditEntry {
    Id id = 0;
    std::string entity;             // "site", "register_entry"
    Id entity_id = 0;
    std::string field, old_value, new_value, who;
    Timestamp at;
};

class SiteStore {
public:
    static constexpr int kSchemaVersion = 2;
    static constexpr const char* kDatabaseName = "sites.sqlite";
    // 'SWST': marks a SQLite file as SiteWalk's sites.
    static constexpr int kApplicationId = 0x53575354;

    // Opens the sites in `root` (made, with an empty store, when missing).
    static std::unique_ptr<SiteStore> open(const std::filesystem::path& root);
    ~SiteStore();
    SiteStore(const SiteStore&) = delete;
    SiteStore& operator=(const SiteStore&) = delete;

    const std::filesystem::path& root() const { return root_; }
    int schemaVersion() const;
    std::string integrityCheck() const;

    // Sites. Names are unique regardless of case; a name is 1 to 120 characters, no control ones.
    SiteRecord createSite(const std::string& name, const std::string& policy_file = "");
    std::optional<SiteRecord> site(const std::string& name) const;
    std::optional<SiteRecord> siteById(Id id) const;
    std::vector<SiteRecord> sites() const;  // by name
    // The folder holding the site's saved map (points, OctoMap, pose graph, floor grid); it
    // exists once a map is saved.
    std::filesystem::path mapDir(const SiteRecord& site) const;
    // Copies the map files of `maps_dir` (an inspection's maps/) into the site's map folder,
    // replacing the one before whole (written beside it, then renamed), and records whose it is.
    void saveSiteMap(Id site_id, const std::filesystem::path& maps_dir, const std::string& inspection_uuid);
    void setPolicyFile(Id site_id, const std::string& policy_file, const std::string& who);

    // Zones and routes (names unique within a site).
    Id addZone(Id site_id, const SiteZone& zone);
    std::vector<SiteZone> zones(Id site_id) const;
    Id addRoute(Id site_id, const SiteRoute& route);
    std::vector<SiteRoute> routes(Id site_id) const;

    // Patrols (names unique within a site) and their runs, oldest first.
    Id addPatrol(const SitePatrol& patrol);
    std::vector<SitePatrol> patrols(Id site_id) const;  // by name
    std::optional<SitePatrol> patrol(Id site_id, const std::string& name) const;
    Id addPatrolRun(const PatrolRun& run);
    std::vector<PatrolRun> patrolRuns(Id patrol_id) const;

    // Visits, oldest first. An inspection is recorded once.
    Id addVisit(const SiteVisit& visit);
    std::vector<SiteVisit> visits(Id site_id) const;
    std::optional<SiteVisit> visit(Id visit_id) const;
    std::optional<SiteVisit> visitOfInspection(const std::string& inspection_uuid) const;

    // The register, by id. applyRegister writes one visit's matching (hazard_register.hpp) in
    // one transaction: new entries, each entry's new state, the observations, the visit marked
    // registered. A visit registers once.
    std::vector<RegisterEntry> registerEntries(Id site_id) const;
    std::optional<RegisterEntry> registerEntry(Id entry_id) const;
    std::vector<RegisterObservation> observations(Id entry_id) const;
    std::vector<RegisterObservation> visitObservations(Id visit_id) const;
    struct NewEntry {
        RegisterEntry entry;                // place, category, clause, title
        std::optional<Id> finding_id;
    };
    struct EntryUpdate {
        Id entry_id = 0;
        RegisterState state = RegisterState::SeenAgain;
        std::optional<Id> finding_id;
        std::string title;                  // seen again: the finding's title ("" keeps it)
        bool suppressed = false;
    };
    void applyRegister(Id visit_id, const std::vector<NewEntry>& created, const std::vector<EntryUpdate>& updates);
    // The inspector's decision on an entry, logged to the audit log.
    void decide(Id entry_id, RegisterDecision decision, const std::string& who);
    std::vector<SiteAuditEntry> auditLog() const;  // oldest first

    sqlite3* handle() const { return db_; }  // for tests only

private:
    SiteStore(std::filesystem::path root, sqlite3* db);
    template <class Fn>
    void transaction(Fn&& fn);
    void logEdit(const std::string& entity, Id entity_id, const std::string& field, const std::string& old_value,
                 const std::string& new_value, const std::string& who);

    std::filesystem::path root_;
    sqlite3* db_ = nullptr;
};

}  // namespace sitewalk::core
