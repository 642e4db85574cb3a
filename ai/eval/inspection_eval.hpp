#pragma once
// Scores inspections against the truth, per scenario and overall, at three levels:
// - frames: the model's latest verdict per frame against the truth (the simulator's ground
//   truth, which the store keeps apart from the frames, a labels file, or, when asked, the
//   inspector's override): the paper's confusion matrix; and, from the simulator's hazards
//   in view, one confusion matrix per hazard category;
// - hazards: a hazard (a Table 1 id such as "A4") is detected when a frame showing it is
//   judged unsafe in its category, with B3's box, when both sides have one, overlapping the
//   hazard's (detectsHazard);
// - findings: findings are matched one to one to the hazards they report (finding_matching.hpp):
//   recall, precision, how far a finding's place lies from the hazard, how well B3's boxes
//   cover the true ones.
// Frames skipped by the frame selection, never assessed, whose analysis failed, or that have
// no truth label are counted apart, not scored. Everything here is plain data; no threads.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ai/eval/confusion_matrix.hpp"
#include "ai/eval/labels_csv.hpp"
#include "core/store/inspection_store.hpp"

namespace sitewalk::ai::eval {

struct EvalOptions {
    std::optional<LabelsTable> labels;  // used for frames without ground truth (and over it when set)
    bool labels_override_gt = true;     // labels file wins over simulator ground truth
    bool use_overrides = false;         // an inspector's override is the truth for its frame
};

// Hazard id -> category, from the scene the inspection was walked in (the caller loads it:
// this library does not read scenes). A hazard missing here has no known category.
using HazardCategories = std::map<std::string, core::HazardCategory>;

// Where a frame's truth and prediction came from, and what they were.
struct FrameOutcome {
    int index = 0;
    std::string image_path;
    std::optional<core::SafetyLabel> truth;
    std::string truth_source;                    // "gt" | "labels" | "override" | ""
    std::optional<core::SafetyLabel> predicted;  // held counts as its label
    std::optional<core::AssessmentStatus> status;  // none: never assessed
    core::Id frame_id = 0;
    bool skipped = false;  // the frame selection skipped it (and no later run assessed it)
    std::optional<core::HazardCategory> predicted_category{};
    std::optional<core::ImageBox> predicted_box{};  // where B3 saw the hazard
    // What the simulator said was in view: each hazard, with its box and map position when
    // stored (inspections before schema 6 have the ids only). The per-category, hazard and
    // finding figures read only this; a labels file or override changes the frame label only.
    bool has_hazard_truth = false;
    std::vector<core::TrueHazardView> in_view{};
};

// A finding as evaluation sees it: every finding of the inspection counts, whoever wrote it
// and whatever its review status.
struct FindingOutcome {
    core::Id id = 0;
    std::string title;
    std::string category;              // as stored: a HazardCategory word or the inspector's own
    std::vector<core::Id> frame_ids;
    std::optional<core::HazardPlace> place;
};

// One inspection, read from its store.
struct InspectionOutcome {
    std::string scenario;
    bool simulated = false;
    std::optional<double> fps;  // camera frames per second, when the inspection's settings say
    std::vector<FrameOutcome> frames;
    std::vector<FindingOutcome> findings;
};

// A share of hits; no value when there was nothing to count.
struct Share {
    int hits = 0;
    int of = 0;
    void add(bool hit) {
        ++of;
        if (hit) ++hits;
    }
    std::optional<double> value() const;
    Share& operator+=(const Share& o);
};

// Measurements kept whole, so that runs merge exactly.
struct Samples {
    std::vector<double> values;
    std::optional<double> median() const;
    std::optional<double> mean() const;
    Samples& operator+=(const Samples& o);
};

// One hazard (id) over the runs of its scenario.
struct HazardScore {
    std::optional<core::HazardCategory> category;  // none: not in the scene's catalogue
    int frames_in_view = 0;
    Share frames;     // scored frames showing it that detect it             frame_recall
    Share detected;   // runs in which a frame detects it                     hazard_recall
    Share found;      // runs in which a finding is matched to it             finding_recall
    Samples position_error_m;  // matched finding's place to the true position
    Samples box_iou;           // B3's box against this hazard's, where it was the hazard matched
};

// One hazard category. Frame level, the category against the rest: a frame is a true
// positive when the simulator had a hazard of the category in view and the verdict is unsafe
// in that category.
struct CategoryScore {
    ConfusionMatrix matrix;
    Share hazards_detected;  // hazard_recall
    Share hazards_found;     // finding_recall
    Share findings_real;     // finding_precision (findings of this category)
    Samples position_error_m;
    Samples box_iou;
    bool empty() const;      // nothing of this category in truth, verdicts or findings
};

struct ScenarioScore {
    std::string scenario;
    ConfusionMatrix matrix;
    int frames = 0;
    int failed = 0;        // analysis failed
    int unassessed = 0;    // never assessed, and not skipped by the frame selection
    int unlabelled = 0;    // a verdict but no truth label
    int skipped = 0;       // skipped by the frame selection
    int truth_frames = 0;    // frames with a truth label
    int truth_unscored = 0;  // of them, without a verdict: skipped, unassessed or failed
    int runs = 0;
    bool simulated = false;
    std::vector<double> fps;  // distinct frame rates of the runs that recorded one, ascending
    int runs_without_fps = 0;  // runs whose settings give no frame rate
    Share hazards_detected;   // hazard_recall: hazards in view in a run, detected by a frame
    Share hazards_found;      // finding_recall: of them, matched by a finding
    Share findings_real;      // finding_precision: findings matched to a hazard
    Samples position_error_m;
    Samples box_iou;
    std::map<core::HazardCategory, CategoryScore> categories;  // every category; see CategoryScore::empty
    std::map<std::string, HazardScore> hazards;                // hazards in view in any run

    // Every frame with truth scored, and every run recorded at 1 frame per second.
    bool paperProtocol() const;
    // Adds another run (or scenario) in; the name stays.
    ScenarioScore& operator+=(const ScenarioScore& o);
};

struct EvalReport {
    std::vector<ScenarioScore> scenarios;  // in the order given
    ScenarioScore overall;                 // scenario "overall": the sum
};

// A verdict counts as detecting a hazard in its frame when it is unsafe, in the hazard's
// category (any category when the hazard's is unknown), and, when B3 gave a box and the
// simulator one for the hazard, the two overlap by more than kDetectionMinIou.
constexpr double kDetectionMinIou = 0.1;
bool detectsHazard(const FrameOutcome& frame, const core::TrueHazardView& view,
                   std::optional<core::HazardCategory> category);

// The scenario name of an inspection: the simulator scene id (info.source), else the
// folder name.
std::string scenarioName(const core::InspectionStore& store);

std::vector<FrameOutcome> collectOutcomes(const core::InspectionStore& store, const EvalOptions& options);
InspectionOutcome collectInspection(const core::InspectionStore& store, const EvalOptions& options);
// Frame, category and hazard figures of one run; no finding figures.
ScenarioScore scoreOutcomes(const std::string& scenario, const std::vector<FrameOutcome>& outcomes,
                            const HazardCategories& categories = {});
// All figures of one run.
ScenarioScore scoreInspection(const InspectionOutcome& inspection, const HazardCategories& categories = {});
// Runs of one scenario are summed into one ScenarioScore, in the order scenarios first appear.
EvalReport buildReport(const std::vector<ScenarioScore>& runs);
EvalReport buildReport(const std::vector<std::pair<std::string, std::vector<FrameOutcome>>>& runs);

// The paper's frame recall on its scenes A, B and C, for its pipeline and for GPT-4o.
struct PaperRecall {
    double pipeline = 0;
    double gpt_4o = 0;
};
std::optional<PaperRecall> paperFrameRecall(const std::string& scenario);

}  // namespace sitewalk::ai::eval
