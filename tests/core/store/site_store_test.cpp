// The site store (sites, zones, visits, the hazard register, decisions and their audit) and the
// register's matching and coverage rules.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>

#include "core/store/hazard_register.hpp"
#include "core/store/site_store.hpp"
#include "tests/core/store/test_util.hpp"

using namespace sitewalk::core;
using sitewalk::core::test::TempDir;

namespace {

SiteVisit visitOf(Id site, const std::string& uuid, std::int64_t t) {
    SiteVisit v;
    v.site_id = site;
    v.inspection_uuid = uuid;
    v.inspection_dir = "/tmp/" + uuid;
    v.started_at = {t};
    v.frame_is_site = true;
    return v;
}

VisitFinding finding(Id id, const std::string& category, double x, double y, const std::string& clause = "") {
    return {id, category, clause, "Finding " + std::to_string(id), {x, y, 0}};
}

RegisterEntry entry(Id id, const std::string& category, double x, double y, const std::string& clause = "") {
    RegisterEntry e;
    e.id = id;
    e.category = category;
    e.clause_id = clause;
    e.position = {x, y, 0};
    return e;
}

const auto kAllCovered = [](const Eigen::Vector3d&) { return true; };

}  // namespace

TEST(SiteStore, sites_have_unique_names_zones_routes_and_survive_reopening) {
    TempDir tmp;
    {
        auto s = SiteStore::open(tmp.path() / "sites");
        EXPECT_EQ(s->schemaVersion(), SiteStore::kSchemaVersion);
        const SiteRecord a = s->createSite("Tower 3", "policy.json");
        EXPECT_FALSE(a.uuid.empty());
        EXPECT_THROW(s->createSite("tower 3"), StoreError) << "names are unique regardless of case";
        EXPECT_THROW(s->createSite(""), StoreError);
        EXPECT_THROW(s->createSite("two\nlines"), StoreError);
        EXPECT_THROW(s->createSite(std::string(121, 'x')), StoreError);
        s->createSite("Annex");
        s->addZone(a.id, {0, "Level 2 east bay", {{0, 0}, {5, 0}, {5, 4}}});
        EXPECT_THROW(s->addZone(a.id, {0, "line", {{0, 0}, {5, 0}}}), StoreError);
        s->addRoute(a.id, {0, "perimeter", R"({"waypoints": []})"});
        s->setPolicyFile(a.id, "strict.json", "ana");
    }
    auto s = SiteStore::open(tmp.path() / "sites");
    const auto all = s->sites();
    ASSERT_EQ(all.size(), 2u);
    EXPECT_EQ(all[0].name, "Annex");
    const auto a = s->site("Tower 3");
    ASSERT_TRUE(a);
    EXPECT_EQ(a->policy_file, "strict.json");
    ASSERT_EQ(s->zones(a->id).size(), 1u);
    EXPECT_EQ(s->zones(a->id)[0].polygon.size(), 3u);
    EXPECT_EQ(s->routes(a->id).at(0).name, "perimeter");
    ASSERT_EQ(s->auditLog().size(), 1u);
    EXPECT_EQ(s->auditLog()[0].new_value, "strict.json");
    EXPECT_EQ(s->integrityCheck(), "ok");
}

TEST(SiteStore, the_site_map_is_copied_whole_and_replaced_whole) {
    TempDir tmp;
    auto s = SiteStore::open(tmp.path() / "sites");
    const SiteRecord site = s->createSite("Yard");
    const auto maps = tmp.path() / "insp" / "maps";
    std::filesystem::create_directories(maps);
    EXPECT_THROW(s->saveSiteMap(site.id, maps, "u1"), StoreError) << "no map.pcd: nothing to keep";
    std::ofstream(maps / "map.pcd") << "first";
    std::ofstream(maps / "graph.json") << "{}";
    s->saveSiteMap(site.id, maps, "u1");
    const auto saved = s->site("Yard");
    EXPECT_EQ(saved->map_inspection_uuid, "u1");
    EXPECT_TRUE(std::filesystem::is_regular_file(s->mapDir(*saved) / "graph.json"));
    std::filesystem::remove(maps / "graph.json");
    std::ofstream(maps / "map.pcd") << "second";
    s->saveSiteMap(site.id, maps, "u2");
    EXPECT_FALSE(std::filesystem::exists(s->mapDir(*saved) / "graph.json")) << "the old map went whole";
    std::ifstream in(s->mapDir(*saved) / "map.pcd");
    std::string text;
    in >> text;
    EXPECT_EQ(text, "second");
    EXPECT_FALSE(std::filesystem::exists(s->mapDir(*saved).parent_path() / "map.partial"));
}

TEST(SiteStore, a_visit_registers_once_in_one_transaction_and_decisions_are_audited) {
    TempDir tmp;
    auto s = SiteStore::open(tmp.path() / "sites");
    const SiteRecord site = s->createSite("Yard");
    const Id v1 = s->addVisit(visitOf(site.id, "u1", 1'000'000'000));
    EXPECT_THROW(s->addVisit(visitOf(site.id, "u1", 5)), StoreError) << "an inspection is one visit";
    auto m1 = matchToRegister({}, {finding(1, "electrical", 9, 7), finding(2, "falls", 8, 14)}, kAllCovered);
    ASSERT_EQ(m1.created.size(), 2u);
    s->applyRegister(v1, m1.created, m1.updates);
    EXPECT_THROW(s->applyRegister(v1, m1.created, m1.updates), StoreError);
    EXPECT_EQ(s->registerEntries(site.id).size(), 2u);

    // Visit 2: the cord is seen 1 m off, the ladder is gone. A failing update rolls all back.
    const Id v2 = s->addVisit(visitOf(site.id, "u2", 2'000'000'000));
    const auto entries = s->registerEntries(site.id);
    auto m2 = matchToRegister(entries, {finding(7, "electrical", 10, 7)}, kAllCovered);
    auto broken = m2.updates;
    broken.push_back({9999, RegisterState::SeenAgain, std::nullopt, "", false});
    EXPECT_THROW(s->applyRegister(v2, m2.created, broken), StoreError);
    EXPECT_FALSE(s->visit(v2)->registered);
    EXPECT_TRUE(s->visitObservations(v2).empty());
    s->applyRegister(v2, m2.created, m2.updates);
    const auto after = s->registerEntries(site.id);
    ASSERT_EQ(after.size(), 2u);
    EXPECT_EQ(after[0].state, RegisterState::SeenAgain);
    EXPECT_EQ(after[0].visits_seen, 2);
    EXPECT_EQ(after[0].first_visit_id, v1);
    EXPECT_EQ(after[0].first_seen.ns, 1'000'000'000);
    EXPECT_EQ(after[0].title, "Finding 7");
    EXPECT_EQ(after[1].state, RegisterState::NotSeen);
    EXPECT_EQ(after[1].visits_seen, 1);
    EXPECT_EQ(s->observations(after[0].id).size(), 2u);

    s->decide(after[1].id, RegisterDecision::Resolved, "ana");
    s->decide(after[0].id, RegisterDecision::FalseAlarm, "ana");
    EXPECT_THROW(s->decide(after[0].id, RegisterDecision::Resolved, ""), StoreError);
    const auto log = s->auditLog();
    ASSERT_EQ(log.size(), 2u);
    EXPECT_EQ(log[0].entity, "register_entry");
    EXPECT_EQ(log[0].new_value, "resolved");
    EXPECT_EQ(log[1].new_value, "false_alarm");
    EXPECT_EQ(log[1].who, "ana");

    // Visit 3: the false alarm is seen again and stays suppressed (no new entry); a hazard at the
    // resolved place is a new one.
    const Id v3 = s->addVisit(visitOf(site.id, "u3", 3'000'000'000));
    auto m3 = matchToRegister(s->registerEntries(site.id), {finding(11, "electrical", 9.5, 7), finding(12, "falls", 8, 14)},
                              kAllCovered);
    ASSERT_EQ(m3.created.size(), 1u);
    EXPECT_EQ(m3.created[0].entry.category, "falls");
    s->applyRegister(v3, m3.created, m3.updates);
    const auto obs = s->visitObservations(v3);
    ASSERT_EQ(obs.size(), 2u);
    EXPECT_TRUE(std::any_of(obs.begin(), obs.end(), [](const RegisterObservation& o) { return o.suppressed; }));

    // A visit in its own frame cannot be compared with the register.
    SiteVisit own = visitOf(site.id, "u4", 4);
    own.frame_is_site = false;
    const Id v4 = s->addVisit(own);
    EXPECT_THROW(s->applyRegister(v4, {}, {}), StoreError);
    EXPECT_EQ(s->integrityCheck(), "ok");
}

TEST(SiteStore, a_newer_or_foreign_database_is_refused_unchanged) {
    TempDir tmp;
    const auto root = tmp.path() / "sites";
    std::filesystem::create_directories(root);
    {
        sqlite3* db = nullptr;
        ASSERT_EQ(sqlite3_open((root / SiteStore::kDatabaseName).c_str(), &db), SQLITE_OK);
        sqlite3_exec(db, "CREATE TABLE other (x); PRAGMA user_version = 3;", nullptr, nullptr, nullptr);
        sqlite3_close(db);
    }
    EXPECT_THROW(SiteStore::open(root), StoreError);
    {
        sqlite3* db = nullptr;
        ASSERT_EQ(sqlite3_open((root / SiteStore::kDatabaseName).c_str(), &db), SQLITE_OK);
        const std::string sql = "PRAGMA application_id = " + std::to_string(SiteStore::kApplicationId) + "; PRAGMA user_version = 7;";
        sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr);
        sqlite3_close(db);
    }
    try {
        SiteStore::open(root);
        FAIL();
    } catch (const StoreError& e) {
        EXPECT_EQ(e.kind(), StoreError::Kind::NewerSchema);
    }
}

TEST(HazardRegister, matching_by_category_radius_and_clause_and_coverage) {
    const std::vector<RegisterEntry> entries = {entry(1, "electrical", 0, 0, "1926.405(a)(2)"),
                                                entry(2, "electrical", 2, 0, "1926.404(b)"),
                                                entry(3, "housekeeping", 20, 0), entry(4, "falls", 40, 0)};
    // One finding between entries 1 and 2, citing entry 2's clause: the clause decides.
    // A housekeeping finding 3.5 m from entry 3: too far, a new one. Entry 4's place was not covered.
    const auto covered = [](const Eigen::Vector3d& p) { return p.x() < 30; };
    const auto m = matchToRegister(entries, {finding(1, "electrical", 0.9, 0, "1926.404(b)"), finding(2, "housekeeping", 23.5, 0),
                                             finding(3, "falls", 0, 0)},
                                   covered);
    std::map<Id, RegisterState> state;
    for (const auto& u : m.updates) state[u.entry_id] = u.state;
    EXPECT_EQ(state[2], RegisterState::SeenAgain);
    EXPECT_EQ(state[1], RegisterState::NotSeen);
    EXPECT_EQ(state[3], RegisterState::NotSeen);
    EXPECT_EQ(state[4], RegisterState::NotCovered);
    ASSERT_EQ(m.created.size(), 2u) << "the far housekeeping finding and the falls finding of another category";
}

TEST(HazardRegister, two_findings_of_one_visit_at_one_place_make_one_entry) {
    const auto m = matchToRegister({}, {finding(1, "ppe", 5, 5), finding(2, "ppe", 5.5, 5), finding(3, "ppe", 9, 5)}, kAllCovered);
    EXPECT_EQ(m.created.size(), 2u);
}

TEST(HazardRegister, a_place_is_covered_only_in_the_cameras_view_and_range) {
    CameraModel cam;  // 100 deg wide, mounted at the base looking along +x
    cam.base_T_camera = Pose3::Identity();
    cam.base_T_camera.translation() = Eigen::Vector3d(0, 0, 0.4);
    FrameRecord f;
    f.pose = Pose3::Identity();
    std::vector<FrameRecord> frames{f};
    EXPECT_TRUE(placeCovered({4, 0, 0.3}, frames, cam));
    EXPECT_TRUE(placeCovered({4, 2, 0.3}, frames, cam)) << "27 deg to the left: inside the 50 deg half field";
    EXPECT_FALSE(placeCovered({-4, 0, 0.3}, frames, cam)) << "behind";
    EXPECT_FALSE(placeCovered({1, 3, 0.3}, frames, cam)) << "72 deg to the left: outside the field";
    EXPECT_FALSE(placeCovered({12, 0, 0.3}, frames, cam)) << "beyond range";
    FrameRecord no_pose;
    EXPECT_FALSE(placeCovered({4, 0, 0.3}, std::vector<FrameRecord>{no_pose}, cam)) << "a frame without a pose covers nothing";
    // The robot turned around: the place behind it is covered.
    FrameRecord turned;
    turned.pose = Pose3(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()));
    frames.push_back(turned);
    EXPECT_TRUE(placeCovered({-4, 0, 0.3}, frames, cam));
}

TEST(SiteStore, patrols_and_their_runs_are_kept_as_data) {
    TempDir tmp;
    const auto root = tmp.path() / "sites";
    Id patrol_id = 0, visit_id = 0;
    {
        auto s = SiteStore::open(root);
        const SiteRecord a = s->createSite("Tower 3");
        const SiteRecord b = s->createSite("Annex");
        const Id route = s->addRoute(a.id, {0, "perimeter", R"({"waypoints": []})"});
        const Id other_route = s->addRoute(b.id, {0, "gate", R"({"waypoints": []})"});
        SitePatrol p;
        p.site_id = a.id;
        p.name = "day shift";
        p.route_id = route;
        p.schedule = {10, {*parseWindow("mon-fri 07:00-17:00"), *parseWindow("sat 09:00-12:00")}, 30};
        patrol_id = s->addPatrol(p);
        EXPECT_THROW(s->addPatrol(p), StoreError) << "names are unique within a site";
        SitePatrol wrong = p;
        wrong.name = "other site's route";
        wrong.route_id = other_route;
        EXPECT_THROW(s->addPatrol(wrong), StoreError);
        wrong = p;
        wrong.name = "no window";
        wrong.schedule.windows.clear();
        EXPECT_THROW(s->addPatrol(wrong), StoreError);
        visit_id = s->addVisit(visitOf(a.id, "u1", 100));
        s->addPatrolRun({0, patrol_id, 1000, true, PatrolOutcome::SkippedBusy, std::nullopt, 80.0, {}});
        s->addPatrolRun({0, patrol_id, 1600, true, PatrolOutcome::Ran, visit_id, 79.5, {}});
        s->addPatrolRun({0, patrol_id, 2200, false, PatrolOutcome::SkippedBattery, std::nullopt, std::nullopt, {}});
        EXPECT_THROW(s->addPatrolRun({0, patrol_id, 2800, true, PatrolOutcome::Ran, 999, 70.0, {}}), StoreError);
    }
    auto s = SiteStore::open(root);
    const auto a = s->site("Tower 3");
    const auto patrols = s->patrols(a->id);
    ASSERT_EQ(patrols.size(), 1u);
    EXPECT_EQ(patrols[0].route_name, "perimeter");
    EXPECT_EQ(patrols[0].schedule.every_minutes, 10);
    EXPECT_EQ(patrols[0].schedule.min_battery_percent, 30);
    ASSERT_EQ(patrols[0].schedule.windows.size(), 2u);
    EXPECT_EQ(windowText(patrols[0].schedule.windows[1]), "sat 09:00-12:00");
    const auto runs = s->patrolRuns(patrol_id);
    ASSERT_EQ(runs.size(), 3u);
    EXPECT_EQ(runs[0].outcome, PatrolOutcome::SkippedBusy);
    EXPECT_TRUE(runs[0].simulated_clock);
    EXPECT_EQ(runs[1].visit_id, visit_id);
    EXPECT_EQ(runs[1].battery_percent, 79.5);
    EXPECT_FALSE(runs[2].battery_percent);
    EXPECT_FALSE(runs[2].simulated_clock);
    EXPECT_EQ(s->integrityCheck(), "ok");
}

TEST(SiteStore, a_version_1_store_is_backed_up_then_upgraded_with_its_data) {
    TempDir tmp;
    const auto root = tmp.path() / "sites";
    {
        // A version 1 store: the tables version 2 adds taken away again, the version set back.
        auto s = SiteStore::open(root);
        const SiteRecord a = s->createSite("Tower 3");
        s->addRoute(a.id, {0, "perimeter", R"({"waypoints": []})"});
        s->addVisit(visitOf(a.id, "u1", 100));
        ASSERT_EQ(sqlite3_exec(s->handle(), "DROP TABLE patrol_runs; DROP TABLE site_patrols; PRAGMA user_version = 1;",
                               nullptr, nullptr, nullptr),
                  SQLITE_OK);
    }
    auto s = SiteStore::open(root);
    EXPECT_EQ(s->schemaVersion(), 2);
    const auto backup = root / "sites.sqlite.v1.bak";
    ASSERT_TRUE(std::filesystem::exists(backup));
    {
        sqlite3* db = nullptr;
        ASSERT_EQ(sqlite3_open_v2(backup.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
        sqlite3_stmt* q = nullptr;
        ASSERT_EQ(sqlite3_prepare_v2(db, "PRAGMA user_version", -1, &q, nullptr), SQLITE_OK);
        ASSERT_EQ(sqlite3_step(q), SQLITE_ROW);
        EXPECT_EQ(sqlite3_column_int(q, 0), 1) << "the backup is the store as it was";
        sqlite3_finalize(q);
        sqlite3_close(db);
    }
    const auto a = s->site("Tower 3");
    ASSERT_TRUE(a);
    EXPECT_EQ(s->visits(a->id).size(), 1u);
    SitePatrol p;
    p.site_id = a->id;
    p.name = "night";
    p.route_id = s->routes(a->id).at(0).id;
    p.schedule = {60, {*parseWindow("daily 20:00-23:00")}, 0};
    EXPECT_GT(s->addPatrol(p), 0);
    EXPECT_EQ(s->integrityCheck(), "ok");
}

TEST(SiteStore, a_busy_site_store_says_it_is_the_site_store) {
    TempDir tmp;
    const auto root = tmp.path() / "sites";
    auto s = SiteStore::open(root);
    auto other = SiteStore::open(root);
    sqlite3_busy_timeout(s->handle(), 0);  // no wait: the other program holds the lock
    ASSERT_EQ(sqlite3_exec(other->handle(), "BEGIN EXCLUSIVE", nullptr, nullptr, nullptr), SQLITE_OK);
    try {
        s->createSite("Tower 3");
        FAIL() << "the write went through a held lock";
    } catch (const StoreError& e) {
        EXPECT_EQ(e.kind(), StoreError::Kind::Busy);
        EXPECT_NE(std::string(e.what()).find("The site store is busy"), std::string::npos) << e.what();
    }
    sqlite3_exec(other->handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}
