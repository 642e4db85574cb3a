// End to end on the simulator, by the paper's protocol: `sitewalk-cli mission --scene A|B|C
// --fps 1 --all-frames` with the four stages running against the fake-ollama program (both
// processes, real sockets), then `sitewalk-cli eval --json`. The report's findings must trace
// to frames, rules, clauses and captions; every hazard the test server detects must be its
// own finding, placed at the hazard.
#include <gtest/gtest.h>

#include <QProcess>
#include <QTemporaryDir>
#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "ai/eval/finding_matching.hpp"
#include "ai/eval/inspection_eval.hpp"
#include "core/store/inspection_store.hpp"
#include "tests/ai/fake_ollama/qt_test_support.hpp"

using namespace sitewalk;

namespace {

struct CliRun {
    int exit_code = -1;
    std::string out;
};

CliRun runCli(const QStringList& args) {
    QProcess cli;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("SITEWALK_DATA_DIR", SITEWALK_SOURCE_DIR);
    cli.setProcessEnvironment(env);
    cli.start(QStringLiteral(SITEWALK_BINARY_DIR "/app/cli/sitewalk-cli"), args);
    if (!cli.waitForFinished(900000)) return {};
    return {cli.exitCode(), (cli.readAllStandardOutput() + cli.readAllStandardError()).toStdString()};
}

// The true hazard a frame's box shows, as `eval` decides it: the view its box overlaps most,
// by more than eval's detection threshold, and when both places are known, placed within
// eval's matching radius of it (a box over a hazard's image that the ray puts metres behind
// it shows something else). Empty when none.
std::string shownHazard(const core::InspectionStore& store, const std::map<core::Id, core::FrameTruth>& truth,
                        core::Id frame_id) {
    const auto a = store.latestAssessment(frame_id);
    const auto t = truth.find(frame_id);
    if (!a || !a->box || t == truth.end()) return {};
    const core::TrueHazardView* best = nullptr;
    for (const auto& v : t->second.views) {
        if (!v.box || v.box->iou(*a->box) <= ai::eval::kDetectionMinIou) continue;
        if (v.position && a->place && a->place->kind != core::PlacementKind::Bearing &&
            (a->place->position - *v.position).head<2>().norm() > ai::eval::kMatchRadiusM)
            continue;
        if (!best || v.box->iou(*a->box) > best->box->iou(*a->box)) best = &v;
    }
    return best ? best->hazard_id : std::string();
}

class CliMission : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(CliMission, every_detected_hazard_is_its_own_finding_placed_at_the_hazard_and_traced) {
    const std::string scene = GetParam();
    test::ensureQtApp();
    QTemporaryDir tmp;
    ASSERT_TRUE(tmp.isValid());
    QProcess fake;
    fake.start(QStringLiteral(SITEWALK_BINARY_DIR "/tests/ai/fake_ollama/fake-ollama"), {"--port", "0"});
    ASSERT_TRUE(fake.waitForStarted(5000));
    ASSERT_TRUE(fake.waitForReadyRead(5000));
    const QString url = QString::fromUtf8(fake.readLine()).trimmed().section(' ', 2);
    ASSERT_TRUE(url.startsWith("http://127.0.0.1:")) << url.toStdString();

    const QString out_dir = tmp.filePath("insp");
    const CliRun mission = runCli({"mission", "--scene", QString::fromStdString(scene), "--out", out_dir, "--endpoint", url,
                                "--speedup", "0", "--fps", "1", "--all-frames", "--seed", "1"});
    fake.terminate();
    fake.waitForFinished(2000);
    ASSERT_EQ(mission.exit_code, 0) << mission.out;
    ASSERT_NE(mission.out.find("analysis: Report written"), std::string::npos) << mission.out;

    auto store = core::InspectionStore::open(out_dir.toStdString(), core::InspectionStore::Mode::ReadOnly);
    EXPECT_EQ(store->integrityCheck(), "ok");
    EXPECT_GT(store->frameCount(), 200) << mission.out;
    ASSERT_TRUE(store->latestReport()) << mission.out;
    const auto findings = store->findings();
    ASSERT_FALSE(findings.empty()) << mission.out;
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

    // No two hazards in one finding: nine in ten of a finding's boxes that show a true hazard
    // show the same one.
    std::map<core::Id, core::FrameTruth> truth;
    for (auto& t : store->frameTruths()) truth[t.frame_id] = t;
    for (const auto& f : findings) {
        std::map<std::string, int> shown;
        for (core::Id fid : f.frame_ids)
            if (const auto h = shownHazard(*store, truth, fid); !h.empty()) ++shown[h];
        int frames = 0, top = 0;
        for (const auto& [h, n] : shown) {
            frames += n;
            top = std::max(top, n);
        }
        EXPECT_GE(top * 10, frames * 9) << f.title << ": its frames show more than one hazard";
    }

    // The scores, by the paper's protocol: every frame scored, and every hazard a frame
    // detects reported by a finding within the matching radius; findings placed within half a
    // metre (median) of the hazards they report.
    const CliRun eval = runCli({"eval", out_dir, "--json"});
    ASSERT_EQ(eval.exit_code, 0) << eval.out;
    const auto j = nlohmann::json::parse(eval.out.substr(eval.out.find('{')));
    const auto& s = j.at("scenes").at(scene);
    for (const char* name : {"frame_recall", "frame_precision", "hazard_recall", "finding_recall", "finding_precision",
                             "position_error_m", "box_iou"})
        EXPECT_TRUE(s.at(name).is_number()) << name << " in " << s.dump();
    int detected = 0;
    for (const auto& [id, h] : s.at("hazards").items()) {
        for (const char* name : {"hazard_recall", "finding_recall", "position_error_m", "box_iou"})
            EXPECT_TRUE(h.contains(name)) << id << " has no " << name;
        if (!h.at("hazard_recall").is_number() || h.at("hazard_recall").get<double>() < 1.0) continue;
        ++detected;
        EXPECT_EQ(h.at("finding_recall"), 1.0) << id << " is detected but no finding reports it: " << h.dump();
    }
    EXPECT_GE(detected, 3) << s.dump();
    EXPECT_LE(s.at("position_error_m").get<double>(), 0.5) << s.dump();
    EXPECT_EQ(s.at("unassessed"), 0) << "the paper's protocol scores every frame";
    // Scenes B and C have loads that can strike: raised on forks and stacked in the aisle.
    if (scene != "A") {
        EXPECT_GT(s.at("categories").at("struck_by").at("hazard_recall").get<double>(), 0.0) << s.dump();
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, CliMission, ::testing::Values("A", "B", "C"),
                         [](const auto& info) { return std::string(info.param); });
