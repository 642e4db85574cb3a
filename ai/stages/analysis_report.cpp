// AnalysisPipeline, part two: B4 over every latest assessment, with temporal fusion,
// held-for-review frames and citation checks against the store.
#include <QLoggingCategory>
#include <algorithm>
#include <functional>
#include <map>
#include <optional>

#include "ai/stages/analysis_jobs.hpp"
#include "ai/stages/analysis_pipeline.hpp"
#include "ai/stages/hazard_instances.hpp"
#include "ai/stages/observation_places.hpp"
#include "ai/stages/report_renderer.hpp"
#include "ai/stages/stage_requests.hpp"
#include "core/review/regeneration.hpp"

Q_DECLARE_LOGGING_CATEGORY(lcStages)

namespace sitewalk::ai::stages {

using nlohmann::json;

// The category the assessment was stored with; inspections from before schema 3 only have
// it in the B3 reply, so it is read from there.
static core::HazardCategory categoryOf(const core::InspectionStore& store, const core::AssessmentRecord& a) {
    if (a.category) return *a.category;
    if (!a.model_call_id) return core::HazardCategory::Other;
    const auto m = store.modelCall(*a.model_call_id);
    if (!m) return core::HazardCategory::Other;
    std::string problem;
    const json j = extractJsonObject(m->raw_reply, &problem);
    const json c = j.is_object() ? j.value("category", json()) : json();
    return (c.is_string() ? core::fromString<core::HazardCategory>(c.get<std::string>()) : std::nullopt)
        .value_or(core::HazardCategory::Other);
}

void AnalysisPipeline::runReport() {
    report_started_ = true;
    try {
        std::map<core::Id, double> t_of;
        std::map<core::Id, int> index_of;
        for (const auto& f : store_.frames()) {
            t_of[f.id] = f.stamp.seconds();
            index_of[f.id] = f.index;
        }
        // Each unsafe frame's hazard on the map first: the hazards are gathered by place.
        const PlacementSummary placement = placeObservations(store_);
        if (!placement.note.empty()) qCInfo(lcStages) << placement.note.c_str();
        std::vector<core::AssessmentRecord> latest = store_.latestAssessments();
        if (latest.empty()) {
            end(true, QStringLiteral("No frame was analysed, so no report was written."));
            return;
        }
        std::vector<FrameVerdict> verdicts;
        std::map<core::Id, core::HazardCategory> category;
        for (const auto& a : latest) {
            category[a.frame_id] = categoryOf(store_, a);
            // A held frame is judged again as it was: unsafe by its severity.
            const bool held = a.status == core::AssessmentStatus::Held;
            verdicts.push_back({a.frame_id, t_of[a.frame_id], held ? core::AssessmentStatus::Ok : a.status,
                                held ? core::SafetyLabel::Unsafe : a.label, a.severity, category[a.frame_id]});
        }
        const FusionResult fusion = fuseVerdicts(verdicts, settings_.fusion);
        const std::set<core::Id> held(fusion.held.begin(), fusion.held.end());
        std::vector<ReportRow> rows;
        std::vector<Observation> observations;
        for (auto& a : latest) {
            const bool hold = held.count(a.frame_id) > 0;
            if ((hold && a.status == core::AssessmentStatus::Ok) || (!hold && a.status == core::AssessmentStatus::Held)) {
                a.status = hold ? core::AssessmentStatus::Held : core::AssessmentStatus::Ok;
                a.id = store_.addAssessment(a);
            }
            ReportRow row{a.frame_id, index_of[a.frame_id], t_of[a.frame_id], a.status, a.label, category[a.frame_id], a.reason, a.severity, {}};
            if (a.cited_rule_id)
                if (const auto r = store_.rule(*a.cited_rule_id)) row.clause_ids = r->clause_ids;
            if (a.status == core::AssessmentStatus::Ok && a.label == core::SafetyLabel::Unsafe)
                observations.push_back({a.frame_id, row.t_s, row.category, a.severity, row.clause_ids, a.place, a.reason});
            rows.push_back(std::move(row));
        }
        const std::vector<HazardInstance> hazards = clusterObservations(observations, settings_.instances);

        const std::string id = std::string("b4_report_") + core::toString(settings_.report_format);
        const PromptTemplate& tpl = prompts_.get(id);
        auto c = std::make_shared<Call>();
        c->request = reportRequest(tpl, store_.info(), rows, hazards, settings_);
        c->hash = promptHash(c->request);
        if (auto cached = store_.latestReport();
            cached && cached->format == settings_.report_format && reusable(cached->model_call_id, c->hash)) {
            ++stats_.cached_artifacts;
            emit reportReady(cached->id);
            end(true, QStringLiteral("Report unchanged (reused)."));
            return;
        }
        c->stage = core::ModelStage::Report;
        c->tpl = &tpl;
        c->validate = [](const std::string& reply) { return parseReport(reply).problem; };
        const auto held_list = fusion.held;
        c->ok = [this, hazards, held_list](core::Id call_id, const std::string& reply) {
            completeReport(call_id, reply, hazards, held_list);
        };
        c->fail = [this](const std::string& why, std::optional<core::Id>) {
            end(false, QString::fromStdString("The report (B4) failed: " + why +
                                              ". The frame assessments are kept; run the analysis again to retry."));
        };
        call(c);
    } catch (const std::exception& e) {
        end(false, QStringLiteral("Analysis stopped: %1").arg(e.what()));
    }
}

// The report model writes the text of each hazard instance; it may not merge, split or drop
// them. A finding is matched to its hazard by "hazard_id", or, when it names none (an older
// or forgetful model), by the hazard most of its frames belong to. A finding that matches no
// hazard, or a hazard already reported, is dropped; a hazard no finding reports is added.
// Every such correction is flagged on the finding or noted in the report.
static std::vector<ParsedFinding> findingsPerHazard(std::vector<ParsedFinding> parsed,
                                                    const std::vector<HazardInstance>& hazards,
                                                    const std::function<bool(const std::string&)>& clause_known,
                                                    const std::function<std::string(core::Id)>& reason_of,
                                                    std::vector<std::string>& notes) {
    std::map<std::string, std::size_t> by_id;
    for (std::size_t i = 0; i < hazards.size(); ++i) by_id[hazards[i].id()] = i;
    std::vector<std::optional<ParsedFinding>> per_hazard(hazards.size());
    for (auto& f : parsed) {
        auto flag = [&f](const std::string& s) { f.flags += (f.flags.empty() ? "" : "; ") + s; };
        std::optional<std::size_t> h;
        if (const auto it = by_id.find(f.hazard_id); it != by_id.end()) {
            h = it->second;
        } else {
            std::size_t best = 0, best_overlap = 0;
            for (std::size_t i = 0; i < hazards.size(); ++i) {
                std::size_t overlap = 0;
                for (long long id : f.frame_ids)
                    overlap += std::count(hazards[i].frame_ids.begin(), hazards[i].frame_ids.end(), id);
                if (overlap > best_overlap && !per_hazard[i]) {
                    best = i;
                    best_overlap = overlap;
                }
            }
            if (best_overlap > 0) {
                h = best;
                flag("matched to hazard " + hazards[best].id() + " by its frames");
            }
        }
        if (!h) {
            notes.push_back("the report model's finding \"" + f.title + "\" names no hazard of the walk" +
                            (f.hazard_id.empty() ? "" : " ('" + f.hazard_id + "')") + " and was dropped");
            continue;
        }
        if (per_hazard[*h]) {
            notes.push_back("a second finding for hazard " + hazards[*h].id() + " (\"" + f.title +
                            "\") was dropped: the report model may not split a hazard");
            continue;
        }
        const HazardInstance& hz = hazards[*h];
        f.hazard_id = hz.id();
        f.frame_ids.assign(hz.frame_ids.begin(), hz.frame_ids.end());
        if (const auto c = core::fromString<core::HazardCategory>(f.category); !c || *c != hz.category) {
            if (!f.category.empty()) flag("category '" + f.category + "' read as the hazard's, " + core::toString(hz.category));
            f.category = core::toString(hz.category);
        }
        std::vector<std::string> clauses;
        for (const auto& cid : f.clause_ids) {
            const bool ours = std::find(hz.clause_ids.begin(), hz.clause_ids.end(), cid) != hz.clause_ids.end();
            if (ours && clause_known(cid)) {
                if (std::find(clauses.begin(), clauses.end(), cid) == clauses.end()) clauses.push_back(cid);
            } else {
                flag(clause_known(cid) ? "dropped citation " + cid + " (not cited by this hazard's frames)"
                                       : "dropped invented clause " + cid);
            }
        }
        if (clauses.empty())
            for (const auto& cid : hz.clause_ids)
                if (clause_known(cid)) clauses.push_back(cid);
        f.clause_ids = std::move(clauses);
        per_hazard[*h] = std::move(f);
    }
    std::vector<ParsedFinding> out;
    for (std::size_t i = 0; i < hazards.size(); ++i) {
        if (per_hazard[i]) {
            out.push_back(std::move(*per_hazard[i]));
            continue;
        }
        const HazardInstance& hz = hazards[i];
        ParsedFinding f;
        f.hazard_id = hz.id();
        f.title = std::string("Unreported ") + core::toString(hz.category) + " hazard";
        f.category = core::toString(hz.category);
        f.severity = std::clamp(hz.max_severity, 1, 5);
        f.frame_ids.assign(hz.frame_ids.begin(), hz.frame_ids.end());
        f.description = hz.reasons.empty() ? reason_of(hz.frame_ids.front()) : hz.reasons.front();
        for (const auto& cid : hz.clause_ids)
            if (clause_known(cid)) f.clause_ids.push_back(cid);
        f.recommendation = "Review the frames and correct the hazard before work continues.";
        f.flags = "added by SiteWalk: the report model left out this hazard";
        notes.push_back("hazard " + hz.id() + " (" + core::toString(hz.category) +
                        "), which the report model left out, was added as a finding");
        out.push_back(std::move(f));
    }
    return out;
}

void AnalysisPipeline::completeReport(core::Id call_id, const std::string& reply,
                                      const std::vector<HazardInstance>& hazards, const std::vector<core::Id>& held) {
    ReportParse parsed = parseReport(reply);
    std::map<core::Id, core::AssessmentRecord> by_frame;
    std::map<core::Id, double> t_of;
    std::map<core::Id, int> index_of;
    std::map<long long, core::Id> id_of_index;  // the model names frames by index (reportRequest)
    std::vector<core::Id> all_frames;           // by index, for the summary's references
    for (const auto& f : store_.frames()) {
        t_of[f.id] = f.stamp.seconds();
        index_of[f.id] = f.index;
        id_of_index[f.index] = f.id;
        all_frames.push_back(f.index);
    }
    for (const auto& a : store_.latestAssessments()) by_frame[a.frame_id] = a;
    auto unsafe = [&](long long id) {
        const auto it = by_frame.find(id);
        return it != by_frame.end() && it->second.status == core::AssessmentStatus::Ok &&
               it->second.label == core::SafetyLabel::Unsafe;
    };
    auto clauseKnown = [&](const std::string& cid) { return store_.clause(cid).has_value(); };
    std::vector<std::string> notes;
    // Invented frames and clauses are flagged first; then each finding takes its hazard's frames.
    for (auto& f : parsed.findings) {
        std::vector<long long> real;
        for (long long index : f.frame_ids) {
            const auto it = id_of_index.find(index);
            if (it != id_of_index.end() && unsafe(it->second)) real.push_back(it->second);
            else f.flags += std::string(f.flags.empty() ? "" : "; ") + "dropped invented frame " + std::to_string(index);
        }
        f.frame_ids = std::move(real);
    }
    // It also drops the clauses no store or hazard knows; what it returns needs no more checks.
    parsed.findings = findingsPerHazard(std::move(parsed.findings), hazards, clauseKnown,
                                        [&](core::Id id) { return by_frame[id].reason; }, notes);
    std::map<std::string, const HazardInstance*> hazard_of;
    for (const auto& hz : hazards) hazard_of[hz.id()] = &hz;

    std::vector<std::string> cited;
    for (const auto& f : parsed.findings) cited.insert(cited.end(), f.clause_ids.begin(), f.clause_ids.end());
    for (const auto& [fid, a] : by_frame)
        if (a.cited_rule_id)
            if (const auto r = store_.rule(*a.cited_rule_id)) cited.insert(cited.end(), r->clause_ids.begin(), r->clause_ids.end());

    ReportContent content;
    content.format = settings_.report_format;
    content.info = store_.info();
    content.summary = checkSummaryReferences(*parsed.summary, all_frames, cited, &notes);
    for (const auto& [fid, t] : t_of) content.frame_times.emplace_back(fid, t);
    content.frame_index = index_of;
    for (const auto& [fid, a] : by_frame) {
        content.frames_assessed += a.status != core::AssessmentStatus::Failed;
        content.frames_unsafe += a.status == core::AssessmentStatus::Ok && a.label == core::SafetyLabel::Unsafe;
        content.frames_failed += a.status == core::AssessmentStatus::Failed;
    }
    content.held = held;
    for (const auto& pf : parsed.findings) {
        core::FindingRecord f;
        f.title = pf.title;
        f.text = pf.description;
        f.severity = pf.severity;
        f.category = core::fromString<core::HazardCategory>(pf.category) ? pf.category : "other";
        f.corrective_action = pf.recommendation;
        f.origin = core::FindingOrigin::Model;
        f.frame_ids.assign(pf.frame_ids.begin(), pf.frame_ids.end());
        f.clause_ids = pf.clause_ids;
        f.flags = pf.flags;
        if (const auto it = hazard_of.find(pf.hazard_id); it != hazard_of.end()) f.place = it->second->place;
        content.findings.push_back(std::move(f));
    }
    content.validation_notes = notes;

    // A second report on the same inspection goes through the review rule: the inspector's
    // findings stay as they are, untouched model findings are replaced, repeats are dropped.
    // The rendered text lists the findings the report ends up with: the inspector's kept
    // ones first, then the model's new ones.
    core::Id report_id = 0;
    const auto current = store_.findings();
    std::optional<core::review::RegenerationPlan> plan;
    ReportContent rendered = content;
    if (!current.empty()) {
        plan = core::review::planRegeneration(current, content.findings);
        rendered.findings.clear();
        for (const auto& f : current)
            if (std::find(plan->keep.begin(), plan->keep.end(), f.id) != plan->keep.end()) rendered.findings.push_back(f);
        rendered.findings.insert(rendered.findings.end(), plan->add.begin(), plan->add.end());
    }
    store_.transaction([&] {
        report_id = store_.addReport({0, settings_.report_format, renderReport(rendered), call_id, core::wallNow()});
        if (!plan) {
            for (auto f : content.findings) {
                f.report_id = report_id;
                store_.addFinding(f);
            }
        } else {
            core::review::applyRegeneration(store_, report_id, *plan, "SiteWalk (B4 report)");
        }
    });
    emit reportReady(report_id);
    end(true, QStringLiteral("Report written with %1 finding(s).").arg(content.findings.size()));
}

}  // namespace sitewalk::ai::stages
