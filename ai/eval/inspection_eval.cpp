#include "ai/eval/inspection_eval.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <unordered_map>
#include <unordered_set>

#include "ai/eval/finding_matching.hpp"

namespace sitewalk::ai::eval {

std::optional<double> Share::value() const {
    if (of == 0) return std::nullopt;
    return static_cast<double>(hits) / of;
}

Share& Share::operator+=(const Share& o) {
    hits += o.hits;
    of += o.of;
    return *this;
}

std::optional<double> Samples::median() const {
    if (values.empty()) return std::nullopt;
    std::vector<double> v = values;
    const std::size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
    if (v.size() % 2 == 1) return v[mid];
    const double upper = v[mid];
    const double lower = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid));
    return (lower + upper) / 2;
}

std::optional<double> Samples::mean() const {
    if (values.empty()) return std::nullopt;
    double sum = 0;
    for (const double x : values) sum += x;
    return sum / static_cast<double>(values.size());
}

Samples& Samples::operator+=(const Samples& o) {
    values.insert(values.end(), o.values.begin(), o.values.end());
    return *this;
}

bool CategoryScore::empty() const {
    return matrix.tp + matrix.fp + matrix.fn == 0 && hazards_detected.of == 0 && findings_real.of == 0;
}

bool ScenarioScore::paperProtocol() const {
    if (truth_frames == 0 || truth_unscored > 0 || fps.empty() || runs_without_fps > 0) return false;
    return std::all_of(fps.begin(), fps.end(), [](double f) { return std::abs(f - 1.0) < 1e-9; });
}

ScenarioScore& ScenarioScore::operator+=(const ScenarioScore& o) {
    matrix += o.matrix;
    frames += o.frames;
    failed += o.failed;
    unassessed += o.unassessed;
    unlabelled += o.unlabelled;
    skipped += o.skipped;
    truth_frames += o.truth_frames;
    truth_unscored += o.truth_unscored;
    runs += o.runs;
    runs_without_fps += o.runs_without_fps;
    simulated = simulated || o.simulated;
    for (const double f : o.fps)
        if (std::find(fps.begin(), fps.end(), f) == fps.end()) fps.push_back(f);
    std::sort(fps.begin(), fps.end());
    hazards_detected += o.hazards_detected;
    hazards_found += o.hazards_found;
    findings_real += o.findings_real;
    position_error_m += o.position_error_m;
    box_iou += o.box_iou;
    for (const auto& [c, s] : o.categories) {
        CategoryScore& mine = categories[c];
        mine.matrix += s.matrix;
        mine.hazards_detected += s.hazards_detected;
        mine.hazards_found += s.hazards_found;
        mine.findings_real += s.findings_real;
        mine.position_error_m += s.position_error_m;
        mine.box_iou += s.box_iou;
    }
    for (const auto& [id, s] : o.hazards) {
        HazardScore& mine = hazards[id];
        if (!mine.category) mine.category = s.category;
        mine.frames_in_view += s.frames_in_view;
        mine.frames += s.frames;
        mine.detected += s.detected;
        mine.found += s.found;
        mine.position_error_m += s.position_error_m;
        mine.box_iou += s.box_iou;
    }
    return *this;
}

bool detectsHazard(const FrameOutcome& frame, const core::TrueHazardView& view,
                   std::optional<core::HazardCategory> category) {
    if (frame.status == core::AssessmentStatus::Failed || frame.predicted != core::SafetyLabel::Unsafe) return false;
    if (category && frame.predicted_category != category) return false;
    if (frame.predicted_box && view.box) return frame.predicted_box->iou(*view.box) > kDetectionMinIou;
    return true;
}

std::string scenarioName(const core::InspectionStore& store) {
    const auto info = store.info();
    if (info.source_kind == core::SourceKind::Simulator && !info.source.empty()) return info.source;
    auto name = store.dir().filename().string();
    if (name.empty()) name = store.dir().parent_path().filename().string();  // "dir/" given
    return name;
}

std::vector<FrameOutcome> collectOutcomes(const core::InspectionStore& store, const EvalOptions& options) {
    std::unordered_map<core::Id, core::AssessmentRecord> latest;
    for (auto& a : store.latestAssessments()) latest.emplace(a.frame_id, std::move(a));
    std::unordered_map<core::Id, core::FrameTruth> ground_truth;
    for (auto& t : store.frameTruths()) ground_truth.emplace(t.frame_id, std::move(t));
    std::unordered_set<core::Id> skipped;
    for (const auto& k : store.skips()) skipped.insert(k.frame_id);
    std::vector<FrameOutcome> out;
    for (const auto& f : store.frames()) {
        FrameOutcome o;
        o.index = f.index;
        o.image_path = f.image_path;
        o.frame_id = f.id;
        // Truth: simulator ground truth, a labels file, an inspector's override (when asked).
        if (auto it = ground_truth.find(f.id); it != ground_truth.end()) {
            const core::FrameTruth& t = it->second;
            if (t.label) {
                o.truth = *t.label;
                o.truth_source = "gt";
            }
            o.has_hazard_truth = true;
            // The views carry boxes and places; inspections before schema 6 have only the ids.
            o.in_view = t.views;
            for (const auto& id : t.hazards)
                if (std::none_of(o.in_view.begin(), o.in_view.end(), [&](const auto& v) { return v.hazard_id == id; }))
                    o.in_view.push_back({id, std::nullopt, std::nullopt});
        }
        if (options.labels && (!o.truth || options.labels_override_gt)) {
            if (auto l = options.labels->lookup(f.index, f.image_path)) {
                o.truth = l;
                o.truth_source = "labels";
            }
        }
        if (options.use_overrides) {
            if (auto ov = store.override_(f.id)) {
                o.truth = ov->label;
                o.truth_source = "override";
            }
        }
        if (auto it = latest.find(f.id); it != latest.end()) {
            const core::AssessmentRecord& a = it->second;
            o.status = a.status;
            if (o.status != core::AssessmentStatus::Failed) {
                o.predicted = a.label;
                o.predicted_category = a.category;
                o.predicted_box = a.box;
                if (!o.predicted) o.status = core::AssessmentStatus::Failed;  // no usable label: counts as failed
            }
        } else {
            o.skipped = skipped.contains(f.id);  // an assessment from a later run wins over the skip
        }
        out.push_back(std::move(o));
    }
    return out;
}

namespace {

// The frame rate an inspection's settings recorded: `fps` (sitewalk-cli mission) or
// `frame_rate` (the console's live analysis).
std::optional<double> recordedFps(const std::string& settings_json) {
    const auto j = nlohmann::json::parse(settings_json, nullptr, false);
    if (!j.is_object()) return std::nullopt;
    for (const char* key : {"fps", "frame_rate"})
        if (j.contains(key) && j[key].is_number()) {
            const double f = j[key].get<double>();
            if (std::isfinite(f) && f > 0) return f;
        }
    return std::nullopt;
}

bool hasVerdict(const FrameOutcome& o) { return o.status && o.status != core::AssessmentStatus::Failed; }

std::optional<core::HazardCategory> categoryOf(const HazardCategories& categories, const std::string& id) {
    if (auto it = categories.find(id); it != categories.end()) return it->second;
    return std::nullopt;
}

// One assessed frame with the simulator's hazards in view: the per-category matrices (this
// category in view against the verdict's category) and B3's box against the box of the hazard
// it overlaps most among those of the verdict's category.
void scoreCategories(ScenarioScore& s, const FrameOutcome& o, const HazardCategories& categories) {
    const bool unsafe = o.predicted == core::SafetyLabel::Unsafe;
    for (auto& [c, cs] : s.categories) {
        const bool in_view = std::any_of(o.in_view.begin(), o.in_view.end(), [&, c = c](const auto& v) {
            return categoryOf(categories, v.hazard_id) == c;
        });
        cs.matrix.add(in_view, unsafe && o.predicted_category == c);
    }
    if (!unsafe || !o.predicted_box) return;
    const core::TrueHazardView* best = nullptr;
    double best_iou = -1;
    for (const auto& v : o.in_view) {
        const auto c = categoryOf(categories, v.hazard_id);
        if (!v.box || (c && o.predicted_category != c)) continue;
        const double iou = o.predicted_box->iou(*v.box);
        if (iou > best_iou) {
            best_iou = iou;
            best = &v;
        }
    }
    if (!best) return;
    s.box_iou.values.push_back(best_iou);
    s.hazards[best->hazard_id].box_iou.values.push_back(best_iou);
    const auto c = categoryOf(categories, best->hazard_id);
    if (const auto category = c ? c : o.predicted_category) s.categories[*category].box_iou.values.push_back(best_iou);
}

ScenarioScore scoreRun(const std::string& scenario, const std::vector<FrameOutcome>& outcomes,
                       const std::vector<FindingOutcome>* findings, const HazardCategories& categories) {
    ScenarioScore s;
    s.scenario = scenario;
    s.runs = 1;
    for (const auto c : core::allValues<core::HazardCategory>()) s.categories[c];

    // Hazards of this run, in the order first seen.
    std::vector<TrueHazard> hazards;
    std::unordered_map<std::string, std::size_t> hazard_at;
    std::vector<int> position_count;
    std::vector<bool> detected;

    for (const auto& o : outcomes) {
        ++s.frames;
        if (o.truth) ++s.truth_frames;
        if (!o.status) {
            ++(o.skipped ? s.skipped : s.unassessed);
            if (o.truth) ++s.truth_unscored;
            continue;
        }
        if (o.status == core::AssessmentStatus::Failed) {
            ++s.failed;
            if (o.truth) ++s.truth_unscored;
            continue;
        }
        if (o.has_hazard_truth) scoreCategories(s, o, categories);
        if (!o.truth) {
            ++s.unlabelled;
            continue;
        }
        s.matrix.add(*o.truth == core::SafetyLabel::Unsafe, o.predicted == core::SafetyLabel::Unsafe);
    }

    // Hazards in view, frame by frame: whether each frame detects it.
    for (const auto& o : outcomes) {
        for (const auto& v : o.in_view) {
            auto [it, fresh] = hazard_at.emplace(v.hazard_id, hazards.size());
            if (fresh) {
                hazards.push_back({v.hazard_id, categoryOf(categories, v.hazard_id), {}, std::nullopt});
                position_count.push_back(0);
                detected.push_back(false);
            }
            TrueHazard& h = hazards[it->second];
            h.frames.push_back(o.frame_id);
            if (v.position) {  // the mean of the positions stored with its views
                const int n = ++position_count[it->second];
                h.position = h.position ? Eigen::Vector3d(*h.position + (*v.position - *h.position) / n) : *v.position;
            }
            HazardScore& hs = s.hazards[v.hazard_id];
            hs.category = h.category;
            ++hs.frames_in_view;
            const bool hit = hasVerdict(o) && detectsHazard(o, v, h.category);
            if (hasVerdict(o)) hs.frames.add(hit);
            if (hit) detected[it->second] = true;
        }
    }
    for (std::size_t i = 0; i < hazards.size(); ++i) {
        s.hazards[hazards[i].id].detected.add(detected[i]);
        s.hazards_detected.add(detected[i]);
        if (hazards[i].category) s.categories[*hazards[i].category].hazards_detected.add(detected[i]);
    }
    // Without the simulator's truth (a video scored from a labels file) no finding can be
    // checked: no finding figure rather than a precision of 0.
    const bool hazard_truth = std::any_of(outcomes.begin(), outcomes.end(), [](const auto& o) { return o.has_hazard_truth; });
    if (!findings || !hazard_truth) return s;

    // Findings against hazards, one to one.
    const auto matches = matchFindings(*findings, hazards);
    std::vector<bool> finding_matched(findings->size(), false), hazard_found(hazards.size(), false);
    for (const auto& m : matches) {
        finding_matched[m.finding] = true;
        hazard_found[m.hazard] = true;
        if (!m.distance_m) continue;
        const TrueHazard& h = hazards[m.hazard];
        s.position_error_m.values.push_back(*m.distance_m);
        s.hazards[h.id].position_error_m.values.push_back(*m.distance_m);
        if (h.category) s.categories[*h.category].position_error_m.values.push_back(*m.distance_m);
    }
    for (std::size_t i = 0; i < hazards.size(); ++i) {
        s.hazards[hazards[i].id].found.add(hazard_found[i]);
        s.hazards_found.add(hazard_found[i]);
        if (hazards[i].category) s.categories[*hazards[i].category].hazards_found.add(hazard_found[i]);
    }
    for (std::size_t i = 0; i < findings->size(); ++i) {
        s.findings_real.add(finding_matched[i]);
        if (const auto c = core::fromString<core::HazardCategory>((*findings)[i].category))
            s.categories[*c].findings_real.add(finding_matched[i]);
    }
    return s;
}

}  // namespace

InspectionOutcome collectInspection(const core::InspectionStore& store, const EvalOptions& options) {
    InspectionOutcome io;
    io.scenario = scenarioName(store);
    const auto info = store.info();
    io.simulated = info.source_kind == core::SourceKind::Simulator;
    io.fps = recordedFps(info.settings_json);
    io.frames = collectOutcomes(store, options);
    for (const auto& f : store.findings()) io.findings.push_back({f.id, f.title, f.category, f.frame_ids, f.place});
    return io;
}

ScenarioScore scoreOutcomes(const std::string& scenario, const std::vector<FrameOutcome>& outcomes,
                            const HazardCategories& categories) {
    return scoreRun(scenario, outcomes, nullptr, categories);
}

ScenarioScore scoreInspection(const InspectionOutcome& inspection, const HazardCategories& categories) {
    ScenarioScore s = scoreRun(inspection.scenario, inspection.frames, &inspection.findings, categories);
    s.simulated = inspection.simulated;
    if (inspection.fps) s.fps.push_back(*inspection.fps);
    else s.runs_without_fps = 1;
    return s;
}

EvalReport buildReport(const std::vector<ScenarioScore>& runs) {
    EvalReport report;
    report.overall.scenario = "overall";
    std::unordered_map<std::string, std::size_t> at;
    for (const auto& one : runs) {
        auto [it, fresh] = at.emplace(one.scenario, report.scenarios.size());
        if (fresh) {
            report.scenarios.emplace_back();
            report.scenarios.back().scenario = one.scenario;
        }
        report.scenarios[it->second] += one;
        report.overall += one;
    }
    return report;
}

EvalReport buildReport(const std::vector<std::pair<std::string, std::vector<FrameOutcome>>>& runs) {
    std::vector<ScenarioScore> scores;
    for (const auto& [scenario, outcomes] : runs) scores.push_back(scoreOutcomes(scenario, outcomes));
    return buildReport(scores);
}

std::optional<PaperRecall> paperFrameRecall(const std::string& scenario) {
    // The paper's frame-level recall per scene: its pipeline, and GPT-4o in its place.
    if (scenario == "A") return PaperRecall{0.922, 0.872};
    if (scenario == "B") return PaperRecall{0.859, 0.817};
    if (scenario == "C") return PaperRecall{0.786, 0.762};
    return std::nullopt;
}

}  // namespace sitewalk::ai::eval
