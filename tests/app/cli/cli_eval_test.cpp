// `sitewalk-cli eval` as a user runs it, on a scene-A inspection built by hand: the hazards'
// categories come from the shipped scene file, the JSON carries every figure by its name,
// the text warns about unscored frames and quotes the paper's recall.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QProcess>
#include <QTemporaryDir>
#include <nlohmann/json.hpp>

#include "core/store/inspection_store.hpp"

using namespace sitewalk;

namespace {

const QString kCli = QStringLiteral(SITEWALK_CLI);

void ensureApp() {
    static int argc = 1;
    static char name[] = "sitewalk_cli_eval_tests";
    static char* argv[] = {name, nullptr};
    if (!QCoreApplication::instance()) new QCoreApplication(argc, argv);
}

struct CliRun {
    int code = -1;
    std::string out, err;
};

CliRun cli(const QStringList& args) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("SITEWALK_DATA_DIR", SITEWALK_SOURCE_DIR);
    env.insert("SITEWALK_LANG", "en");
    p.setProcessEnvironment(env);
    p.start(kCli, args);
    EXPECT_TRUE(p.waitForFinished(60000));
    return {p.exitCode(), p.readAllStandardOutput().toStdString(), p.readAllStandardError().toStdString()};
}

core::ImageBox box(double x0, double y0, double x1, double y1) { return *core::ImageBox::checked(x0, y0, x1, y1); }

// Scene A at 2 fps: A4 and A5 (both electrical cords) in view; B3 boxed A4 only; one finding
// merges the two, placed 0.3 m from A4; one frame skipped by the selection.
void makeSceneA(const QString& dir) {
    core::InspectionInfo info;
    info.site = "Scene A (simulated)";
    info.source_kind = core::SourceKind::Simulator;
    info.source = "A";
    info.settings_json = R"({"scene": "A", "fps": 2})";
    auto store = core::InspectionStore::create(dir.toStdString(), info);
    const std::vector<std::uint8_t> jpeg{0xFF, 0xD8, 0xFF, 0xD9};
    const Eigen::Vector3d a4{4.0, 1.0, 0.0}, a5{9.0, 2.0, 0.0};
    std::vector<core::Id> ids;
    for (int i = 0; i < 4; ++i) {
        core::FrameRecord f;
        f.index = i;
        f.stamp = core::Timestamp::fromSeconds(i * 0.5);
        ids.push_back(store->addFrame(f, jpeg, "jpg"));
    }
    const auto a4_box = box(0.1, 0.5, 0.3, 0.9), a5_box = box(0.6, 0.6, 0.9, 0.95);
    store->setFrameTruth({ids[0], std::nullopt, core::SafetyLabel::Unsafe, {"A4", "A5"},
                          {{"A4", a4_box, a4}, {"A5", a5_box, a5}}});
    store->setFrameTruth({ids[1], std::nullopt, core::SafetyLabel::Unsafe, {"A4", "A5"},
                          {{"A4", a4_box, a4}, {"A5", a5_box, a5}}});
    store->setFrameTruth({ids[2], std::nullopt, core::SafetyLabel::Unsafe, {"A5"}, {{"A5", a5_box, a5}}});
    store->setFrameTruth({ids[3], std::nullopt, core::SafetyLabel::Safe, {}, {}});
    core::AssessmentRecord a;
    a.label = core::SafetyLabel::Unsafe;
    a.severity = 5;
    a.category = core::HazardCategory::Electrical;
    a.box = a4_box;  // IoU 1 with A4, 0 with A5
    for (int i : {0, 1}) {
        a.frame_id = ids[static_cast<std::size_t>(i)];
        store->addAssessment(a);
    }
    store->markSkipped(ids[2], "near-duplicate of frame 1");
    core::AssessmentRecord safe;
    safe.frame_id = ids[3];
    safe.label = core::SafetyLabel::Safe;
    safe.severity = 1;
    store->addAssessment(safe);
    core::FindingRecord f;
    f.title = "Extension cords without GFCI protection";
    f.category = "electrical";
    f.severity = 4;
    f.frame_ids = {ids[0], ids[1]};
    core::HazardPlace place;
    place.kind = core::PlacementKind::Floor;
    place.position = {4.0, 1.3, 0.0};
    place.uncertainty_m = 0.25;
    f.place = place;
    store->addFinding(f);
}

}  // namespace

TEST(CliEval, json_names_every_figure_per_scene_category_and_hazard) {
    ensureApp();
    QTemporaryDir tmp;
    ASSERT_TRUE(tmp.isValid());
    const QString dir = tmp.filePath("scene_a");
    makeSceneA(dir);
    const CliRun r = cli({"eval", dir, "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    // The keys of the frame-level evaluation are kept.
    ASSERT_EQ(j["scenarios"].size(), 1u);
    EXPECT_EQ(j["scenarios"][0]["scenario"], "A");
    EXPECT_EQ(j["scenarios"][0]["confusion"]["tp"], 2);
    EXPECT_EQ(j["overall"]["scored"], 3);
    EXPECT_EQ(j["overall"]["recall"], 1.0);

    const auto& a = j["scenes"]["A"];
    EXPECT_EQ(a["frames"], 4);
    EXPECT_EQ(a["skipped"], 1);
    EXPECT_EQ(a["unscored_with_truth"], 1);
    EXPECT_EQ(a["paper_protocol"], false);
    EXPECT_EQ(a["frame_recall"], 1.0);
    EXPECT_EQ(a["frame_precision"], 1.0);
    EXPECT_EQ(a["hazard_recall"], 0.5);     // A4 detected; A5's box never matched
    EXPECT_EQ(a["finding_recall"], 0.5);    // one finding for both cords
    EXPECT_EQ(a["finding_precision"], 1.0);
    EXPECT_NEAR(a["position_error_m"].get<double>(), 0.3, 1e-9);
    EXPECT_NEAR(a["box_iou"].get<double>(), 1.0, 1e-9);
    EXPECT_NEAR(a["paper"]["frame_recall"].get<double>(), 0.922, 1e-9);
    EXPECT_NEAR(a["paper"]["gpt_4o_frame_recall"].get<double>(), 0.872, 1e-9);

    // A4 and A5 are electrical in resources/scenes/A.json.
    const auto& el = a["categories"]["electrical"];
    EXPECT_EQ(el["frames_scored_in_view"], 2);
    EXPECT_EQ(el["frame_recall"], 1.0);
    EXPECT_EQ(el["hazard_recall"], 0.5);
    EXPECT_EQ(el["finding_recall"], 0.5);
    EXPECT_EQ(el["finding_precision"], 1.0);
    EXPECT_FALSE(a["categories"].contains("falls"));
    EXPECT_EQ(a["hazards"]["A4"]["category"], "electrical");
    EXPECT_EQ(a["hazards"]["A4"]["hazard_recall"], 1.0);
    EXPECT_EQ(a["hazards"]["A4"]["finding_recall"], 1.0);
    EXPECT_NEAR(a["hazards"]["A4"]["position_error_m"].get<double>(), 0.3, 1e-9);
    EXPECT_EQ(a["hazards"]["A5"]["hazard_recall"], 0.0);
    EXPECT_EQ(a["hazards"]["A5"]["finding_recall"], 0.0);
    EXPECT_EQ(a["hazards"]["A5"]["frames_in_view"], 3);
    EXPECT_EQ(a["hazards"]["A5"]["frames_scored"], 2);
    EXPECT_TRUE(a["hazards"]["A5"]["position_error_m"].is_null());
    EXPECT_EQ(j["overall"]["categories"]["electrical"]["hazard_recall"], 0.5);
    EXPECT_EQ(a["hazards_never_in_view"], (nlohmann::json{"A1", "A2", "A3"}));  // scene A's others

    // The unscored frame and the frame rate are said in words.
    ASSERT_GE(j["warnings"].size(), 2u);
    const std::string warning = j["warnings"][0];
    EXPECT_NE(warning.find("1 of 4 frames with ground truth were not scored"), std::string::npos) << warning;
    EXPECT_NE(warning.find("--fps 1 --all-frames"), std::string::npos) << warning;
}

TEST(CliEval, text_warns_about_unscored_frames_and_quotes_the_papers_recall) {
    ensureApp();
    QTemporaryDir tmp;
    ASSERT_TRUE(tmp.isValid());
    const QString dir = tmp.filePath("scene_a");
    makeSceneA(dir);
    const CliRun r = cli({"eval", dir});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("sitewalk-cli mission --scene A --fps 1 --all-frames"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("recorded at 2 frames per second"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("92.2 %"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("87.2 %"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("electrical"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("A5"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("A: never in view, so not scored: A1, A2, A3"), std::string::npos) << r.out;
}
