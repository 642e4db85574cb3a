// A patrol as a user sets it up and runs it on the simulator (`site route`, `site patrol`,
// `patrol`) against the fake-ollama program, on the simulated clock: every 10 simulated
// minutes, three walks (the first maps the site, the next two localize on its map), the
// register updated after each, a run due while the robot is busy skipped and logged; then a
// low battery skips every run and no walk starts. Last, a visit with `--nav --slam` localizes on
// the site's map, and `--slam-map` is refused with the reason.
#include <gtest/gtest.h>

#include <QProcess>
#include <QTemporaryDir>
#include <nlohmann/json.hpp>

#include "core/store/site_store.hpp"

using namespace sitewalk;
using nlohmann::json;

namespace {

const QString kCli = QStringLiteral(SITEWALK_CLI);
const QString kFake = QStringLiteral(SITEWALK_FAKE_OLLAMA);
const std::string kSource = SITEWALK_SOURCE_DIR;

struct CliRun {
    int rc = -1;
    std::string out, err;
};

CliRun cli(const QString& data_home, const QStringList& args) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("SITEWALK_DATA_DIR", QString::fromStdString(kSource));
    env.insert("SITEWALK_LANG", "en");
    env.insert("XDG_DATA_HOME", data_home);
    env.insert("TZ", "Europe/Madrid");  // the schedule's local times, whatever the machine's zone
    p.setProcessEnvironment(env);
    p.start(kCli, args);
    p.waitForFinished(600000);
    return {p.exitCode(), p.readAllStandardOutput().toStdString(), p.readAllStandardError().toStdString()};
}

}  // namespace

TEST(CliPatrol, every_ten_simulated_minutes_three_walks_fill_the_register_and_skips_are_logged) {
    QTemporaryDir tmp;
    ASSERT_TRUE(tmp.isValid());
    const QString home = tmp.filePath("data");
    const QString site = "Scene A patrol";
    CliRun r = cli(home, {"site", "create", site});
    ASSERT_EQ(r.rc, 0) << r.err;
    r = cli(home, {"site", "route", site, "entrance", "--mission",
                   QString::fromStdString(kSource + "/tests/app/cli/patrol_route.json")});
    ASSERT_EQ(r.rc, 0) << r.err;
    r = cli(home, {"site", "patrol", site, "day shift", "--route", "nowhere", "--every", "10m", "--window", "mon-fri 07:00-17:00"});
    EXPECT_EQ(r.rc, 2);
    EXPECT_NE(r.err.find("has no route named \"nowhere\""), std::string::npos) << r.err;
    r = cli(home, {"site", "patrol", site, "day shift", "--route", "entrance", "--every", "10m", "--window", "mon-fri 17:00-07:00"});
    EXPECT_EQ(r.rc, 2) << "a window ends after it starts";
    r = cli(home, {"site", "patrol", site, "day shift", "--route", "entrance", "--every", "10m", "--window",
                   "mon-fri 07:00-17:00", "--min-battery", "30"});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.out.find("every 10 min, mon-fri 07:00-17:00, when the battery is above 30 %"), std::string::npos) << r.out;

    QProcess fake;
    fake.start(kFake, {"--port", "0"});
    ASSERT_TRUE(fake.waitForStarted(5000));
    ASSERT_TRUE(fake.waitForReadyRead(5000));
    const QString url = QString::fromUtf8(fake.readLine()).trimmed().section(' ', 2);
    // Monday 14 December 2026, 06:55: the first run is due at 07:00 while the robot is still busy
    // (until 07:05), then 07:10, 07:20 and 07:30 walk.
    r = cli(home, {"patrol", site, "--out", tmp.filePath("runs"), "--from", "2026-12-14 06:55", "--runs", "3", "--busy-until",
                   "2026-12-14 07:05", "--fps", "1", "--endpoint", url, "--json"});
    fake.terminate();
    fake.waitForFinished(2000);
    ASSERT_EQ(r.rc, 0) << r.err << r.out;
    const json j = json::parse(r.out);
    std::printf("[ patrol ] %s\n", j["runs"].dump().c_str());
    ASSERT_EQ(j["runs"].size(), 4u);
    EXPECT_EQ(j["runs"][0]["due_at"], "2026-12-14 07:00");
    EXPECT_EQ(j["runs"][0]["outcome"], "skipped_busy");
    for (int i = 1; i <= 3; ++i) {
        EXPECT_EQ(j["runs"][i]["due_at"], "2026-12-14 07:" + std::to_string(i) + "0");
        EXPECT_EQ(j["runs"][i]["outcome"], "ran") << i;
        EXPECT_EQ(j["runs"][i]["frame"], "site") << i;
        EXPECT_TRUE(j["runs"][i]["registered"].get<bool>()) << i;
        EXPECT_LT(j["runs"][i]["sim_seconds"].get<double>(), 600) << "a walk ends before the next run is due";
    }
    EXPECT_EQ(j["next_run"], "2026-12-14 07:40");
    // The first walk made the register's entries; the next two saw them again at the same place.
    EXPECT_GE(j["runs"][1]["register"]["new"].get<int>(), 1);
    for (int i = 2; i <= 3; ++i) {
        EXPECT_EQ(j["runs"][i]["register"]["new"], 0) << i;
        EXPECT_GE(j["runs"][i]["register"]["seen_again"].get<int>(), 1) << i;
    }

    auto sites = core::SiteStore::open((home + "/SiteWalk/sitewalk/sites").toStdString());
    const auto s = sites->site(site.toStdString());
    ASSERT_TRUE(s);
    const auto visits = sites->visits(s->id);
    ASSERT_EQ(visits.size(), 3u);
    for (const auto& v : visits) EXPECT_TRUE(v.registered);
    const auto patrol = sites->patrol(s->id, "day shift");
    ASSERT_TRUE(patrol);
    auto runs = sites->patrolRuns(patrol->id);
    ASSERT_EQ(runs.size(), 4u);
    EXPECT_EQ(runs[0].outcome, core::PatrolOutcome::SkippedBusy);
    EXPECT_FALSE(runs[0].visit_id);
    for (int i = 1; i <= 3; ++i) {
        EXPECT_EQ(runs[i].visit_id, visits[i - 1].id) << "each walk is its own visit, in order";
        EXPECT_TRUE(runs[i].simulated_clock);
        EXPECT_EQ(runs[i].due_at - runs[i - 1].due_at, 600);
    }
    // Every visit after the first registered each entry it saw again.
    for (const auto& e : sites->registerEntries(s->id))
        if (e.first_visit_id == visits[0].id && e.state == core::RegisterState::SeenAgain) {
            EXPECT_EQ(e.visits_seen, 3);
        }

    // At 25 % the robot stays docked: 08:00, 08:10 and 08:20 are skipped for the battery; no walk.
    r = cli(home, {"patrol", site, "day shift", "--out", tmp.filePath("runs"), "--from", "2026-12-14 08:00", "--until",
                   "2026-12-14 08:25", "--battery", "25", "--no-ai"});
    EXPECT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.out.find("2026-12-14 08:20  skipped: the battery was too low (battery 25.0 %)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("No walk ran"), std::string::npos) << r.out;
    runs = sites->patrolRuns(patrol->id);
    ASSERT_EQ(runs.size(), 7u);
    for (int i = 4; i < 7; ++i) EXPECT_EQ(runs[i].outcome, core::PatrolOutcome::SkippedBattery);
    EXPECT_EQ(sites->visits(s->id).size(), 3u);

    // `site show` says the schedule, the runs logged and the next run.
    r = cli(home, {"site", "show", site});
    EXPECT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.out.find("Patrol: day shift, route entrance, every 10 min"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("7 runs logged"), std::string::npos) << r.out;

    // A visit of the known site with the navigation's own SLAM localizes on the site's map too:
    // its stored poses are in the site's frame, against the simulator's truth in that frame.
    r = cli(home, {"mission", "--scene", "A", "--site", site, "--nav", "--slam", "--goal", "4.5,2.6,45", "--no-ai", "--fps", "1",
                   "--out", tmp.filePath("slam"), "--json"});
    ASSERT_EQ(r.rc, 0) << r.err << r.out;
    const json slam = json::parse(r.out);
    EXPECT_EQ(slam["site"]["frame"], "site");
    EXPECT_EQ(slam["navigation"]["localization"], "slam");
    EXPECT_LT(slam["localization"]["frame_pose_error_max_m"].get<double>(), 0.1);
    EXPECT_GT(slam["localization"]["frames_with_pose"].get<int>(), 5);
    r = cli(home, {"mission", "--scene", "A", "--site", site, "--nav", "--slam-map", "--no-ai", "--out", tmp.filePath("slam_map")});
    EXPECT_EQ(r.rc, 2);
    EXPECT_NE(r.err.find("--slam-map plans on a map built from nothing"), std::string::npos) << r.err;
}
