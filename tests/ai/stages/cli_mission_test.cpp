// End to end on the simulator: `sitewalk-cli mission --scene A` with the four stages running
// against the fake-ollama program (both processes, real sockets). The report's findings must
// trace to frames, rules, clauses and captions.
#include <gtest/gtest.h>

#include <QProcess>
#include <QTemporaryDir>
#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "core/store/inspection_store.hpp"
#include "tests/ai/fake_ollama/qt_test_support.hpp"

using namespace sitewalk;

TEST(CliMission, scene_a_with_the_four_stages_gives_findings_that_trace_to_frames_rules_clauses_and_captions) {
    test::ensureQtApp();
    QTemporaryDir tmp;
    ASSERT_TRUE(tmp.isValid());
    QProcess fake;
    fake.start(QStringLiteral(SITEWALK_BINARY_DIR "/tests/ai/fake_ollama/fake-ollama"), {"--port", "0"});
    ASSERT_TRUE(fake.waitForStarted(5000));
    ASSERT_TRUE(fake.waitForReadyRead(5000));
    const QString url = QString::fromUtf8(fake.readLine()).trimmed().section(' ', 2);
    ASSERT_TRUE(url.startsWith("http://127.0.0.1:")) << url.toStdString();

    // 150 simulated seconds of scene A's route reach the cords in water (A4, A5).
    const QString out_dir = tmp.filePath("insp");
    QProcess cli;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("SITEWALK_DATA_DIR", SITEWALK_SOURCE_DIR);
    cli.setProcessEnvironment(env);
    cli.start(QStringLiteral(SITEWALK_BINARY_DIR "/app/cli/sitewalk-cli"),
              {"mission", "--scene", "A", "--out", out_dir, "--endpoint", url, "--speedup", "0", "--fps", "1",
               "--max-seconds", "150", "--seed", "1"});
    ASSERT_TRUE(cli.waitForFinished(600000));
    const std::string log = (cli.readAllStandardOutput() + cli.readAllStandardError()).toStdString();
    fake.terminate();
    fake.waitForFinished(2000);
    // The walk stops at the time limit before the route ends, which the CLI reports with exit
    // code 1; anything else non-zero is a failure.
    ASSERT_TRUE(cli.exitCode() == 0 || (cli.exitCode() == 1 && log.find("time limit reached") != std::string::npos))
        << log;
    ASSERT_NE(log.find("analysis: Report written"), std::string::npos) << log;

    auto store = core::InspectionStore::open(out_dir.toStdString(), core::InspectionStore::Mode::ReadOnly);
    EXPECT_EQ(store->integrityCheck(), "ok");
    EXPECT_GT(store->frameCount(), 100) << log;
    ASSERT_TRUE(store->latestReport()) << log;
    const auto findings = store->findings();
    ASSERT_FALSE(findings.empty()) << log;
    for (const auto& f : findings) {
        const auto trace = store->traceFinding(f.id);
        ASSERT_FALSE(trace.frames.empty()) << f.title;
        EXPECT_FALSE(trace.finding.clause_ids.empty()) << f.title;
        for (const auto& c : trace.clauses) EXPECT_FALSE(c.text.empty()) << c.clause_id;
        for (const auto& fr : trace.frames) {
            EXPECT_TRUE(fr.frame.pose) << "frame " << fr.frame.index << " has no pose";
            ASSERT_TRUE(fr.caption) << "frame " << fr.frame.index;
            EXPECT_FALSE(fr.caption->text.empty());
            ASSERT_TRUE(fr.retrieval) << "frame " << fr.frame.index;
            EXPECT_FALSE(fr.retrieval->clauses.empty());
            ASSERT_TRUE(fr.rules) << "frame " << fr.frame.index;
            EXPECT_EQ(fr.rules->rules.size(), 4u);
            ASSERT_TRUE(fr.assessment) << "frame " << fr.frame.index;
            EXPECT_EQ(fr.assessment->label, core::SafetyLabel::Unsafe);
            EXPECT_GE(fr.assessment->severity, 4);
            EXPECT_FALSE(fr.clauses.empty());
            EXPECT_FALSE(fr.calls.empty());
            EXPECT_TRUE(std::filesystem::exists(store->absolute(fr.frame.image_path))) << fr.frame.image_path;
        }
    }

    // One finding per hazard, placed at the hazard: the true hazard each frame's box shows is
    // the view its box overlaps most. Scene A's two cords in water (A4, A5: one category, two
    // places) are two findings, each with frames that show its own cord and a place on the
    // map within a metre of the simulator's centre of that hazard's surfaces.
    std::map<core::Id, core::FrameTruth> truth;
    for (auto& t : store->frameTruths()) truth[t.frame_id] = t;
    std::map<std::string, Eigen::Vector3d> where;
    for (const auto& [id, t] : truth)
        for (const auto& v : t.views)
            if (v.position) where[v.hazard_id] = *v.position;
    std::set<std::string> cords;
    for (const auto& f : findings) {
        if (f.category != "electrical") continue;
        std::map<std::string, int> shown;
        for (core::Id fid : f.frame_ids) {
            const auto a = store->latestAssessment(fid);
            const auto t = truth.find(fid);
            if (!a || !a->box || t == truth.end()) continue;
            const core::TrueHazardView* best = nullptr;
            for (const auto& v : t->second.views)
                if (v.box && v.box->iou(*a->box) > 0 && (!best || v.box->iou(*a->box) > best->box->iou(*a->box))) best = &v;
            if (best) ++shown[best->hazard_id];
        }
        ASSERT_FALSE(shown.empty()) << f.title << ": no frame's box shows a true hazard";
        const auto top = std::max_element(shown.begin(), shown.end(),
                                          [](const auto& a, const auto& b) { return a.second < b.second; });
        int frames = 0;
        for (const auto& [h, n] : shown) frames += n;
        EXPECT_GE(top->second * 10, frames * 9) << f.title << ": its frames show more than one hazard";
        EXPECT_TRUE(cords.insert(top->first).second) << top->first << " is in two findings";
        ASSERT_TRUE(f.place) << f.title;
        EXPECT_NE(f.place->kind, core::PlacementKind::Bearing) << f.title;
        const double error = (f.place->position - where.at(top->first)).head<2>().norm();
        EXPECT_LE(error, 1.0) << f.title << " is " << error << " m from " << top->first;
    }
    EXPECT_EQ(cords, (std::set<std::string>{"A4", "A5"})) << "the two cords in water are two findings";
}
