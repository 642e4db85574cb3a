// Hazard-level evaluation on inspections built by hand in a store: what was scored, frame
// figures per category, recall per hazard id, findings matched one to one to hazards, how
// far their places lie from the hazards, and how B3's boxes overlap the true ones.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "ai/eval/finding_matching.hpp"
#include "ai/eval/inspection_eval.hpp"

using namespace sitewalk;
using namespace sitewalk::ai::eval;
namespace fs = std::filesystem;
using core::HazardCategory;

namespace {

// Scene A's Table 1 hazards, as the CLI reads them from resources/scenes/A.json.
const HazardCategories kSceneA{{"A1", HazardCategory::Falls},
                               {"A2", HazardCategory::Housekeeping},
                               {"A3", HazardCategory::Ppe},
                               {"A4", HazardCategory::Electrical},
                               {"A5", HazardCategory::Electrical}};

core::ImageBox box(double x0, double y0, double x1, double y1) { return *core::ImageBox::checked(x0, y0, x1, y1); }

core::HazardPlace placedAt(double x, double y, double z, core::PlacementKind kind = core::PlacementKind::Map) {
    core::HazardPlace p;
    p.kind = kind;
    p.position = {x, y, z};
    p.uncertainty_m = 0.2;
    return p;
}

// A hazard in view of a frame.
struct Seen {
    std::string id;
    std::optional<core::ImageBox> box{};
    std::optional<Eigen::Vector3d> at{};
};

// One frame: what was in view (unsafe when anything is) and what became of it.
struct Shot {
    std::vector<Seen> truth;
    std::string verdict;  // "safe" | "unsafe" | "failed" | "skipped" (by the selection) | "" (never assessed)
    std::optional<HazardCategory> category{};
    std::optional<core::ImageBox> box{};
};

struct Found {
    std::string category;
    std::vector<int> frames;  // indices into the shots
    std::optional<core::HazardPlace> place{};
};

fs::path freshDir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("sitewalk_hazard_eval_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    return d;
}

std::unique_ptr<core::InspectionStore> makeWalk(const fs::path& dir, const std::vector<Shot>& shots,
                                                const std::vector<Found>& findings = {},
                                                const std::string& settings = R"({"scene": "A", "fps": 1})") {
    core::InspectionInfo info;
    info.site = "Scene A (simulated)";
    info.source_kind = core::SourceKind::Simulator;
    info.source = "A";
    info.settings_json = settings;
    auto store = core::InspectionStore::create(dir, info);
    const std::vector<std::uint8_t> jpeg{0xFF, 0xD8, 0xFF, 0xD9};
    std::vector<core::Id> ids;
    for (std::size_t i = 0; i < shots.size(); ++i) {
        const Shot& s = shots[i];
        core::FrameRecord f;
        f.index = static_cast<int>(i);
        f.stamp = core::Timestamp::fromSeconds(static_cast<double>(i));
        const core::Id id = store->addFrame(f, jpeg, "jpg");
        ids.push_back(id);
        core::FrameTruth t;
        t.frame_id = id;
        t.label = s.truth.empty() ? core::SafetyLabel::Safe : core::SafetyLabel::Unsafe;
        for (const auto& seen : s.truth) {
            t.hazards.push_back(seen.id);
            t.views.push_back({seen.id, seen.box, seen.at});
        }
        store->setFrameTruth(t);
        if (s.verdict.empty()) continue;
        if (s.verdict == "skipped") {
            store->markSkipped(id, "near-duplicate of the frame before");
            continue;
        }
        core::AssessmentRecord a;
        a.frame_id = id;
        if (s.verdict == "failed") {
            a.status = core::AssessmentStatus::Failed;
        } else {
            a.label = core::fromString<core::SafetyLabel>(s.verdict);
            a.severity = a.label == core::SafetyLabel::Unsafe ? 5 : 1;
            a.category = s.category;
            a.box = s.box;
        }
        store->addAssessment(a);
    }
    for (const auto& found : findings) {
        core::FindingRecord f;
        f.title = found.category + " hazard";
        f.category = found.category;
        f.severity = 4;
        for (const int i : found.frames) f.frame_ids.push_back(ids.at(static_cast<std::size_t>(i)));
        f.place = found.place;
        store->addFinding(f);
    }
    return store;
}

ScenarioScore scoreWalk(const fs::path& dir, const std::vector<Shot>& shots, const std::vector<Found>& findings = {},
                        const std::string& settings = R"({"scene": "A", "fps": 1})") {
    auto store = makeWalk(dir, shots, findings, settings);
    const auto inspection = collectInspection(*store, {});
    store.reset();
    fs::remove_all(dir);
    return scoreInspection(inspection, kSceneA);
}

constexpr auto kElectrical = HazardCategory::Electrical;
constexpr auto kPpe = HazardCategory::Ppe;

}  // namespace

TEST(HazardEval, frames_skipped_never_assessed_or_failed_are_counted_apart_and_break_the_papers_protocol) {
    const std::vector<Shot> shots{{{{"A4"}}, "unsafe", kElectrical},
                                  {{{"A4"}}, "skipped"},
                                  {{{"A4"}}, "skipped"},
                                  {{}, ""},
                                  {{}, "failed"},
                                  {{}, "safe"}};
    const auto s = scoreWalk(freshDir("coverage"), shots);
    EXPECT_EQ(s.frames, 6);
    EXPECT_EQ(s.truth_frames, 6);
    EXPECT_EQ(s.matrix.total(), 2);
    EXPECT_EQ(s.skipped, 2);
    EXPECT_EQ(s.unassessed, 1);
    EXPECT_EQ(s.failed, 1);
    EXPECT_EQ(s.truth_unscored, 4);
    EXPECT_FALSE(s.paperProtocol());
    // A4's skipped frames are not scored, but A4 still counts as in view in them.
    EXPECT_EQ(s.hazards.at("A4").frames_in_view, 3);
    EXPECT_EQ(s.hazards.at("A4").frames.of, 1);

    const auto all = scoreWalk(freshDir("coverage_all"), {{{{"A4"}}, "unsafe", kElectrical}, {{}, "safe"}});
    EXPECT_EQ(all.truth_unscored, 0);
    EXPECT_TRUE(all.paperProtocol());
    const auto at_two_fps =
        scoreWalk(freshDir("coverage_2fps"), {{{{"A4"}}, "unsafe", kElectrical}}, {}, R"({"fps": 2})");
    EXPECT_EQ(at_two_fps.fps, std::vector<double>{2.0});
    EXPECT_FALSE(at_two_fps.paperProtocol());
}

TEST(HazardEval, a_frame_assessed_after_it_was_skipped_is_scored) {
    const fs::path dir = freshDir("skip_then_assess");
    auto store = makeWalk(dir, {{{{"A4"}}, "skipped"}});
    core::AssessmentRecord a;
    a.frame_id = store->frames().front().id;
    a.label = core::SafetyLabel::Unsafe;
    a.severity = 5;
    a.category = kElectrical;
    store->addAssessment(a);
    const auto s = scoreInspection(collectInspection(*store, {}), kSceneA);
    EXPECT_EQ(s.skipped, 0);
    EXPECT_EQ(s.matrix.tp, 1);
    store.reset();
    fs::remove_all(dir);
}

TEST(HazardEval, per_category_a_frame_is_a_true_positive_only_when_the_verdict_names_the_category_in_view) {
    const std::vector<Shot> shots{
        {{{"A4"}}, "unsafe", kElectrical},          // electrical TP
        {{{"A4"}}, "unsafe", kPpe},                 // electrical FN, ppe FP; still a TP frame
        {{{"A3"}, {"A4"}}, "unsafe", kPpe},         // ppe TP, electrical FN
        {{}, "unsafe", kElectrical},                // electrical FP
        {{{"A3"}}, "safe"},                         // ppe FN
        {{}, "safe"},                               // TN everywhere
    };
    const auto s = scoreWalk(freshDir("categories"), shots);
    EXPECT_EQ(s.matrix.tp, 3);
    EXPECT_EQ(s.matrix.fp, 1);
    EXPECT_EQ(s.matrix.fn, 1);
    EXPECT_EQ(s.matrix.tn, 1);
    const auto& el = s.categories.at(kElectrical).matrix;
    EXPECT_EQ(el.tp, 1);
    EXPECT_EQ(el.fn, 2);
    EXPECT_EQ(el.fp, 1);
    EXPECT_EQ(el.tn, 2);
    EXPECT_DOUBLE_EQ(el.recall(), 1.0 / 3.0);
    EXPECT_DOUBLE_EQ(el.precision(), 0.5);
    const auto& ppe = s.categories.at(kPpe).matrix;
    EXPECT_EQ(ppe.tp, 1);
    EXPECT_EQ(ppe.fp, 1);
    EXPECT_EQ(ppe.fn, 1);
    EXPECT_EQ(ppe.tn, 3);
    EXPECT_TRUE(s.categories.at(HazardCategory::Falls).empty());  // nothing of it anywhere
}

TEST(HazardEval, a_hazard_is_detected_by_a_frame_unsafe_in_its_category_whose_box_overlaps_it) {
    const auto a4_box = box(0.10, 0.50, 0.30, 0.90), a5_box = box(0.60, 0.60, 0.90, 0.95);
    const std::vector<Shot> shots{
        // Both cords in view, B3 boxed the work light's cord: A4 is detected, A5 is not.
        {{{"A4", a4_box}, {"A5", a5_box}}, "unsafe", kElectrical, box(0.12, 0.52, 0.30, 0.88)},
        // The guardrail missing, called a PPE problem: not a detection of A1.
        {{{"A1"}}, "unsafe", kPpe},
        // The hard hat missing, judged unsafe without a box: detected.
        {{{"A3", box(0.4, 0.1, 0.5, 0.3)}}, "unsafe", kPpe},
        {{{"A2"}}, "safe"},
    };
    const auto s = scoreWalk(freshDir("hazards"), shots);
    EXPECT_EQ(s.hazards.at("A4").detected.value(), 1.0);
    EXPECT_EQ(s.hazards.at("A5").detected.value(), 0.0);
    EXPECT_EQ(s.hazards.at("A1").detected.value(), 0.0);
    EXPECT_EQ(s.hazards.at("A3").detected.value(), 1.0);
    EXPECT_EQ(s.hazards.at("A2").detected.value(), 0.0);
    EXPECT_EQ(s.hazards_detected.hits, 2);
    EXPECT_EQ(s.hazards_detected.of, 5);
    EXPECT_EQ(s.categories.at(kElectrical).hazards_detected.value(), 0.5);
    EXPECT_EQ(s.hazards.at("A4").category, kElectrical);
    EXPECT_EQ(s.hazards.at("A5").frames.value(), 0.0);  // its one scored frame did not detect it
}

TEST(HazardEval, a_hazard_of_no_known_category_is_detected_by_an_unsafe_verdict_of_any_category) {
    const fs::path dir = freshDir("unknown_category");
    auto store = makeWalk(dir, {{{{"Z9"}}, "unsafe", kPpe}});
    const auto s = scoreInspection(collectInspection(*store, {}), kSceneA);
    EXPECT_FALSE(s.hazards.at("Z9").category.has_value());
    EXPECT_EQ(s.hazards.at("Z9").detected.value(), 1.0);
    EXPECT_EQ(s.categories.at(kPpe).matrix.fp, 1);  // no ppe hazard known to be in view
    store.reset();
    fs::remove_all(dir);
}

TEST(HazardEval, a_finding_that_merges_two_hazards_finds_one_of_them) {
    // Scene A's two cords, one "electrical" finding over both: the issue's 1:17-4:31 finding.
    const Eigen::Vector3d a4{4.0, 1.0, 0.0}, a5{9.0, 2.0, 0.0};
    const std::vector<Shot> shots{{{{"A4", std::nullopt, a4}}, "unsafe", kElectrical},
                                  {{{"A4", std::nullopt, a4}, {"A5", std::nullopt, a5}}, "unsafe", kElectrical},
                                  {{{"A5", std::nullopt, a5}}, "unsafe", kElectrical}};
    const auto merged = scoreWalk(freshDir("merged"), shots, {{"electrical", {0, 1, 2}}});
    EXPECT_EQ(merged.hazards_found.value(), 0.5);
    EXPECT_EQ(merged.findings_real.value(), 1.0);
    EXPECT_EQ(merged.categories.at(kElectrical).hazards_found.value(), 0.5);
    EXPECT_FALSE(merged.position_error_m.median().has_value());  // the finding has no place

    const auto apart = scoreWalk(freshDir("apart"), shots, {{"electrical", {0, 1}}, {"electrical", {1, 2}}});
    EXPECT_EQ(apart.hazards_found.value(), 1.0);
    EXPECT_EQ(apart.findings_real.value(), 1.0);
}

TEST(HazardEval, a_second_finding_of_the_same_hazard_is_not_a_real_hazard_again) {
    const Eigen::Vector3d a4{4.0, 1.0, 0.0};
    const std::vector<Shot> shots{{{{"A4", std::nullopt, a4}}, "unsafe", kElectrical},
                                  {{{"A4", std::nullopt, a4}}, "unsafe", kElectrical}};
    const auto s = scoreWalk(freshDir("twice"), shots,
                             {{"electrical", {0}, placedAt(4.0, 1.5, 0.0)}, {"electrical", {1}, placedAt(4.0, 1.1, 0.0)}});
    EXPECT_EQ(s.hazards_found.value(), 1.0);
    EXPECT_EQ(s.findings_real.value(), 0.5);
    ASSERT_EQ(s.position_error_m.values.size(), 1u);
    EXPECT_NEAR(s.position_error_m.values.front(), 0.1, 1e-9);  // the nearer one is the match
}

TEST(HazardEval, findings_of_the_wrong_category_or_frames_are_not_real_hazards) {
    const std::vector<Shot> shots{{{{"A4"}}, "unsafe", kElectrical}, {{}, "unsafe", kPpe}};
    const auto s = scoreWalk(freshDir("wrong"), shots,
                             {{"electrical", {0}}, {"ppe", {0}}, {"ppe", {1}}, {"loose boards", {0}}});
    EXPECT_EQ(s.hazards_found.value(), 1.0);
    EXPECT_EQ(s.findings_real.hits, 1);
    EXPECT_EQ(s.findings_real.of, 4);
    EXPECT_EQ(s.categories.at(kPpe).findings_real.value(), 0.0);
    EXPECT_EQ(s.categories.at(kElectrical).findings_real.value(), 1.0);
}

TEST(HazardEval, findings_of_an_inspection_without_the_simulators_truth_are_not_scored) {
    const fs::path dir = freshDir("video");
    core::InspectionInfo info;
    info.source_kind = core::SourceKind::Video;
    info.source = "/videos/site.mp4";
    auto store = core::InspectionStore::create(dir, info);
    core::FrameRecord f;
    f.index = 0;
    const std::vector<std::uint8_t> jpeg{0xFF, 0xD8, 0xFF, 0xD9};
    const core::Id id = store->addFrame(f, jpeg, "jpg");
    core::FindingRecord finding;
    finding.title = "Cord in water";
    finding.category = "electrical";
    finding.frame_ids = {id};
    store->addFinding(finding);
    EvalOptions opt;
    opt.labels = parseLabelsCsv("frame,label\n0,unsafe\n");
    const auto inspection = collectInspection(*store, opt);
    EXPECT_FALSE(inspection.simulated);
    ASSERT_EQ(inspection.findings.size(), 1u);
    const auto s = scoreInspection(inspection, {});
    EXPECT_EQ(s.findings_real.of, 0);
    EXPECT_FALSE(s.findings_real.value().has_value());
    EXPECT_FALSE(s.hazards_found.value().has_value());
    EXPECT_EQ(s.fps, std::vector<double>{});
    EXPECT_EQ(s.runs_without_fps, 1);
    store.reset();
    fs::remove_all(dir);
}

TEST(HazardEval, a_placed_finding_30_cm_off_has_a_position_error_of_0_3_m) {
    const Eigen::Vector3d a4{4.0, 1.0, 0.0};
    const std::vector<Shot> shots{{{{"A4", std::nullopt, a4}}, "unsafe", kElectrical}};
    const auto s = scoreWalk(freshDir("placed"), shots, {{"electrical", {0}, placedAt(4.0, 1.3, 0.0)}});
    ASSERT_TRUE(s.position_error_m.median().has_value());
    EXPECT_NEAR(*s.position_error_m.median(), 0.3, 1e-9);
    EXPECT_NEAR(*s.hazards.at("A4").position_error_m.median(), 0.3, 1e-9);
    EXPECT_NEAR(*s.categories.at(kElectrical).position_error_m.median(), 0.3, 1e-9);

    // A bearing knows only the direction from the camera: no distance to score.
    const auto bearing = scoreWalk(freshDir("bearing"), shots,
                                   {{"electrical", {0}, placedAt(0, 0, 0.3, core::PlacementKind::Bearing)}});
    EXPECT_EQ(bearing.hazards_found.value(), 1.0);
    EXPECT_FALSE(bearing.position_error_m.median().has_value());
}

TEST(HazardEval, two_findings_on_the_same_frames_go_to_the_hazards_nearest_their_places) {
    // A4 and A5 in view together in every frame: only the places tell the findings apart.
    const Eigen::Vector3d a4{4.0, 1.0, 0.0}, a5{9.0, 2.0, 0.0};
    const std::vector<Shot> shots{
        {{{"A4", std::nullopt, a4}, {"A5", std::nullopt, a5}}, "unsafe", kElectrical},
        {{{"A4", std::nullopt, a4}, {"A5", std::nullopt, a5}}, "unsafe", kElectrical}};
    const auto s = scoreWalk(freshDir("nearest"), shots,
                             {{"electrical", {0, 1}, placedAt(9.0, 2.4, 0.0)},    // at A5
                              {"electrical", {0, 1}, placedAt(4.0, 1.0, 0.2)}});  // at A4
    EXPECT_EQ(s.hazards_found.value(), 1.0);
    EXPECT_NEAR(*s.hazards.at("A5").position_error_m.median(), 0.4, 1e-9);
    EXPECT_NEAR(*s.hazards.at("A4").position_error_m.median(), 0.2, 1e-9);
    EXPECT_NEAR(*s.position_error_m.median(), 0.3, 1e-9);  // median of 0.2 and 0.4
}

TEST(HazardEval, box_iou_is_the_overlap_of_b3s_box_with_the_true_box_of_the_hazard_it_shows) {
    // Truth 0.2 x 0.2, B3's box shifted by half its width: intersection 0.02, union 0.06.
    const std::vector<Shot> shots{
        {{{"A4", box(0.1, 0.1, 0.3, 0.3)}, {"A3", box(0.15, 0.1, 0.35, 0.3)}}, "unsafe", kElectrical,
         box(0.2, 0.1, 0.4, 0.3)},
        {{{"A5", box(0.5, 0.5, 0.7, 0.7)}}, "unsafe", kElectrical, box(0.5, 0.5, 0.7, 0.7)},  // exact: 1
        {{{"A5", box(0.5, 0.5, 0.7, 0.7)}}, "unsafe", kElectrical},  // no box from B3: not counted
        {{{"A5"}}, "unsafe", kElectrical, box(0.5, 0.5, 0.7, 0.7)},  // no true box: not counted
        {{{"A5", box(0.5, 0.5, 0.7, 0.7)}}, "safe", std::nullopt, box(0.5, 0.5, 0.7, 0.7)},  // not unsafe
    };
    const auto s = scoreWalk(freshDir("iou"), shots);
    // Frame 0 scores against A4 (the electrical hazard), not the better-overlapping A3 (PPE).
    ASSERT_EQ(s.box_iou.values.size(), 2u);
    EXPECT_NEAR(*s.hazards.at("A4").box_iou.mean(), 1.0 / 3.0, 1e-9);
    EXPECT_NEAR(*s.hazards.at("A5").box_iou.mean(), 1.0, 1e-9);
    EXPECT_FALSE(s.hazards.at("A3").box_iou.mean().has_value());
    EXPECT_NEAR(*s.box_iou.mean(), (1.0 / 3.0 + 1.0) / 2, 1e-9);
    EXPECT_NEAR(*s.categories.at(kElectrical).box_iou.mean(), (1.0 / 3.0 + 1.0) / 2, 1e-9);
}

TEST(HazardEval, runs_of_a_scene_add_up_per_hazard) {
    const Eigen::Vector3d a4{4.0, 1.0, 0.0};
    const fs::path d1 = freshDir("run1"), d2 = freshDir("run2"), d3 = freshDir("run3");
    std::vector<ScenarioScore> runs;
    runs.push_back(scoreWalk(d1, {{{{"A4", std::nullopt, a4}}, "unsafe", kElectrical}},
                             {{"electrical", {0}, placedAt(4.1, 1.0, 0.0)}}));
    runs.push_back(scoreWalk(d2, {{{{"A4", std::nullopt, a4}}, "safe"}}));
    runs.push_back(scoreWalk(d3, {{{{"A4", std::nullopt, a4}}, "unsafe", kElectrical}},
                             {{"electrical", {0}, placedAt(4.0, 1.5, 0.0)}}, R"({"fps": 2})"));
    const auto report = buildReport(runs);
    ASSERT_EQ(report.scenarios.size(), 1u);
    const auto& a = report.scenarios.front();
    EXPECT_EQ(a.runs, 3);
    EXPECT_EQ(a.fps, (std::vector<double>{1.0, 2.0}));
    const auto& a4_score = a.hazards.at("A4");
    EXPECT_EQ(a4_score.detected.hits, 2);
    EXPECT_EQ(a4_score.detected.of, 3);
    EXPECT_EQ(a4_score.found.hits, 2);
    EXPECT_NEAR(*a4_score.position_error_m.median(), 0.3, 1e-9);  // median of 0.1 and 0.5
    EXPECT_EQ(report.overall.hazards_detected.of, 3);
    EXPECT_EQ(report.overall.categories.at(kElectrical).matrix.tp, 2);
}

TEST(HazardEval, the_papers_recall_is_known_for_its_three_scenes) {
    ASSERT_TRUE(paperFrameRecall("A").has_value());
    EXPECT_DOUBLE_EQ(paperFrameRecall("A")->pipeline, 0.922);
    EXPECT_DOUBLE_EQ(paperFrameRecall("B")->pipeline, 0.859);
    EXPECT_DOUBLE_EQ(paperFrameRecall("C")->pipeline, 0.786);
    EXPECT_DOUBLE_EQ(paperFrameRecall("A")->gpt_4o, 0.872);
    EXPECT_DOUBLE_EQ(paperFrameRecall("B")->gpt_4o, 0.817);
    EXPECT_DOUBLE_EQ(paperFrameRecall("C")->gpt_4o, 0.762);
    EXPECT_FALSE(paperFrameRecall("corridor").has_value());
}

TEST(FindingMatching, one_finding_is_matched_to_one_hazard_and_the_nearest_pair_first) {
    std::vector<FindingOutcome> findings(2);
    findings[0].category = "electrical";
    findings[0].frame_ids = {1, 2};
    findings[0].place = placedAt(1, 0, 0);
    findings[1].category = "electrical";
    findings[1].frame_ids = {2};
    const std::vector<TrueHazard> hazards{{"A4", kElectrical, {1, 2}, Eigen::Vector3d(0, 0, 0)},
                                          {"A5", kElectrical, {2}, Eigen::Vector3d(1.2, 0, 0)}};
    const auto matches = matchFindings(findings, hazards);
    ASSERT_EQ(matches.size(), 2u);
    EXPECT_EQ(matches[0].finding, 0u);  // 0.2 m from A5 beats 1 m from A4
    EXPECT_EQ(matches[0].hazard, 1u);
    EXPECT_NEAR(*matches[0].distance_m, 0.2, 1e-9);
    EXPECT_EQ(matches[1].finding, 1u);  // no place: the hazard left that shares its frame
    EXPECT_EQ(matches[1].hazard, 0u);
    EXPECT_FALSE(matches[1].distance_m.has_value());
}

// A finding that shares the hazard's frames but is placed in another aisle points the reader
// to the wrong place: it does not report the hazard, and the hazard stays missed.
TEST(FindingMatching, a_finding_placed_beyond_the_radius_does_not_report_the_hazard) {
    std::vector<FindingOutcome> findings(2);
    findings[0].category = "electrical";
    findings[0].frame_ids = {1};
    findings[0].place = placedAt(kMatchRadiusM + 0.5, 0, 0);
    findings[1].category = "electrical";
    findings[1].frame_ids = {1};
    findings[1].place = placedAt(kMatchRadiusM - 0.5, 0, 0);
    const std::vector<TrueHazard> hazards{{"A4", kElectrical, {1}, Eigen::Vector3d(0, 0, 0)}};
    auto matches = matchFindings(findings, hazards);
    ASSERT_EQ(matches.size(), 1u);
    EXPECT_EQ(matches[0].finding, 1u);
    findings.pop_back();
    matches = matchFindings(findings, hazards);
    EXPECT_TRUE(matches.empty());
}
