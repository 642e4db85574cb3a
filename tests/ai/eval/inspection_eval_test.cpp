// Scoring real inspection stores: ground truth per frame, labels files, overrides, failures.
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "ai/eval/inspection_eval.hpp"

using namespace sitewalk;
using namespace sitewalk::ai::eval;
namespace fs = std::filesystem;

namespace {

struct FrameSpec {
    std::optional<std::string> gt;
    std::string verdict;  // "safe" | "unsafe" | "failed" | "" (not assessed)
};

fs::path freshDir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("sitewalk_eval_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    return d;
}

std::unique_ptr<core::InspectionStore> makeInspection(const fs::path& dir, const std::string& scene,
                                                      const std::vector<FrameSpec>& frames) {
    core::InspectionInfo info;
    info.site = "Scene " + scene + " (simulated)";
    info.source_kind = "simulator";
    info.source = scene;
    auto store = core::InspectionStore::create(dir, info);
    const std::vector<std::uint8_t> jpeg{0xFF, 0xD8, 0xFF, 0xD9};
    for (std::size_t i = 0; i < frames.size(); ++i) {
        core::FrameRecord f;
        f.index = static_cast<int>(i);
        f.stamp = core::Timestamp::fromSeconds(static_cast<double>(i));
        f.gt_label = frames[i].gt;
        const core::Id id = store->addFrame(f, jpeg, "jpg");
        if (frames[i].verdict.empty()) continue;
        core::AssessmentRecord a;
        a.frame_id = id;
        if (frames[i].verdict == "failed") {
            a.status = "failed";
        } else {
            a.label = frames[i].verdict;
            a.severity = a.label == "unsafe" ? 5 : 1;
        }
        store->addAssessment(a);
    }
    return store;
}

}  // namespace

TEST(InspectionEval, scores_latest_assessments_against_simulator_ground_truth) {
    const fs::path dir = freshDir("gt");
    auto store = makeInspection(dir, "A",
                                {{"unsafe", "unsafe"}, {"unsafe", "safe"}, {"safe", "unsafe"}, {"safe", "safe"},
                                 {"safe", "failed"}, {"unsafe", ""}, {std::nullopt, "safe"}});
    EXPECT_EQ(scenarioName(*store), "A");
    const auto s = scoreOutcomes("A", collectOutcomes(*store, {}));
    EXPECT_EQ(s.frames, 7);
    EXPECT_EQ(s.matrix.tp, 1);
    EXPECT_EQ(s.matrix.fn, 1);
    EXPECT_EQ(s.matrix.fp, 1);
    EXPECT_EQ(s.matrix.tn, 1);
    EXPECT_EQ(s.failed, 1);
    EXPECT_EQ(s.unassessed, 1);
    EXPECT_EQ(s.unlabelled, 1);
    fs::remove_all(dir);
}

TEST(InspectionEval, a_re_run_counts_only_the_newest_assessment) {
    const fs::path dir = freshDir("rerun");
    auto store = makeInspection(dir, "B", {{"unsafe", "safe"}});
    core::AssessmentRecord again;
    again.frame_id = store->frames().front().id;
    again.label = "unsafe";
    again.severity = 4;
    store->addAssessment(again);
    const auto s = scoreOutcomes("B", collectOutcomes(*store, {}));
    EXPECT_EQ(s.matrix.tp, 1);
    EXPECT_EQ(s.matrix.fn, 0);
    fs::remove_all(dir);
}

TEST(InspectionEval, a_labels_file_supplies_truth_for_frames_without_ground_truth) {
    const fs::path dir = freshDir("labels");
    auto store = makeInspection(dir, "V", {{std::nullopt, "unsafe"}, {std::nullopt, "safe"}, {"safe", "unsafe"}});
    EvalOptions opt;
    opt.labels = parseLabelsCsv("frame,label\n0,unsafe\n1,unsafe\n2,unsafe\n");
    const auto outcomes = collectOutcomes(*store, opt);
    EXPECT_EQ(outcomes[0].truth_source, "labels");
    const auto s = scoreOutcomes("V", outcomes);
    EXPECT_EQ(s.matrix.tp, 2);  // frame 2: the labels file wins over ground truth by default
    EXPECT_EQ(s.matrix.fn, 1);
    opt.labels_override_gt = false;
    const auto kept_gt = scoreOutcomes("V", collectOutcomes(*store, opt));
    EXPECT_EQ(kept_gt.matrix.fp, 1);
    fs::remove_all(dir);
}

TEST(InspectionEval, overrides_become_the_truth_only_when_asked) {
    const fs::path dir = freshDir("override");
    auto store = makeInspection(dir, "C", {{"safe", "unsafe"}});
    core::FrameOverride o;
    o.frame_id = store->frames().front().id;
    o.label = "unsafe";
    o.reason = "cord in water, hidden behind the cart";
    o.who = "inspector";
    store->setOverride(o);
    EXPECT_EQ(scoreOutcomes("C", collectOutcomes(*store, {})).matrix.fp, 1);
    EvalOptions opt;
    opt.use_overrides = true;
    const auto outcomes = collectOutcomes(*store, opt);
    EXPECT_EQ(outcomes[0].truth_source, "override");
    EXPECT_EQ(scoreOutcomes("C", outcomes).matrix.tp, 1);
    fs::remove_all(dir);
}

TEST(InspectionEval, report_sums_runs_of_a_scenario_and_all_scenarios_overall) {
    std::vector<FrameOutcome> a1{{0, "", "unsafe", "gt", "unsafe", "ok"}, {1, "", "safe", "gt", "safe", "ok"}};
    std::vector<FrameOutcome> a2{{0, "", "unsafe", "gt", "safe", "ok"}};
    std::vector<FrameOutcome> b{{0, "", "safe", "gt", "unsafe", "ok"}, {1, "", "safe", "gt", std::nullopt, "failed"}};
    const auto r = buildReport({{"A", a1}, {"B", b}, {"A", a2}});
    ASSERT_EQ(r.scenarios.size(), 2u);
    EXPECT_EQ(r.scenarios[0].scenario, "A");
    EXPECT_EQ(r.scenarios[0].matrix.tp, 1);
    EXPECT_EQ(r.scenarios[0].matrix.fn, 1);
    EXPECT_EQ(r.scenarios[0].matrix.tn, 1);
    EXPECT_EQ(r.scenarios[1].matrix.fp, 1);
    EXPECT_EQ(r.scenarios[1].failed, 1);
    EXPECT_EQ(r.overall.scenario, "overall");
    EXPECT_EQ(r.overall.matrix.total(), 4);
    EXPECT_EQ(r.overall.frames, 5);
    EXPECT_EQ(r.overall.failed, 1);
}

TEST(InspectionEval, scenario_of_a_video_inspection_is_its_folder_name) {
    const fs::path dir = freshDir("walk_tuesday");
    core::InspectionInfo info;
    info.source_kind = "video";
    info.source = "/videos/site.mp4";
    auto store = core::InspectionStore::create(dir, info);
    EXPECT_EQ(scenarioName(*store), dir.filename().string());
    fs::remove_all(dir);
}
