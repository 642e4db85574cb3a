// sitewalk-cli eval DIR [DIR...] [--labels labels.csv] [--use-overrides] [--json]: scores
// inspections against the truth per scenario and overall (ai/eval/inspection_eval.hpp):
// frames (the paper's confusion matrix, accuracy, precision, recall, F1, section 5 equations
// 1-4), per hazard category, per hazard id, and findings against hazards; says how many
// frames went unscored; prints the paper's frame recall beside ours. The hazards' categories
// come from the scene a simulator inspection was walked in, read here (ai/eval reads no scene).
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QStringList>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "ai/eval/inspection_eval.hpp"
#include "app/cli/cli_text.hpp"
#include "app/cli/command.hpp"
#include "robot/sim/scene_loader.hpp"

namespace sitewalk::cli {

namespace {

using ai::eval::CategoryScore;
using ai::eval::HazardScore;
using ai::eval::ScenarioScore;

// The hazards' categories of the scene a simulator inspection was walked in: the scene file
// its settings name when that file is still there and is the same scene, else the shipped
// scene of that id. `problem` says why there are none.
struct SceneCatalogue {
    ai::eval::HazardCategories categories;
    QString problem;
};

SceneCatalogue loadCatalogue(const core::InspectionInfo& info) {
    SceneCatalogue out;
    if (info.source_kind != core::SourceKind::Simulator) return out;
    try {
        std::optional<robot::sim::Scene> scene;
        const auto settings = nlohmann::json::parse(info.settings_json, nullptr, false);
        if (settings.is_object() && settings.contains("scene_file") && settings["scene_file"].is_string()) {
            const std::filesystem::path file = settings["scene_file"].get<std::string>();
            std::error_code ec;
            if (file.extension() == ".json" && std::filesystem::is_regular_file(file, ec)) {
                scene = robot::sim::loadScene(file);
                if (scene->id != info.source) scene.reset();  // the file was changed since
            }
        }
        if (!scene) {
            const auto shipped = robot::sim::shippedScenes();
            if (std::find(shipped.begin(), shipped.end(), info.source) == shipped.end()) {
                out.problem = tr("no scene file of scene %1 was found").arg(QString::fromStdString(info.source));
                return out;
            }
            scene = robot::sim::loadSceneByName(info.source);
        }
        for (const auto& h : scene->hazards)
            if (const auto c = core::fromString<core::HazardCategory>(robot::sim::toString(h.category)))
                out.categories[h.id] = *c;
    } catch (const std::exception& e) {
        out.problem = QString::fromUtf8(e.what());
    }
    return out;
}

nlohmann::json orNull(std::optional<double> v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

std::optional<double> frameRecall(const ai::eval::ConfusionMatrix& m) {
    return m.tp + m.fn > 0 ? std::optional(m.recall()) : std::nullopt;
}
std::optional<double> framePrecision(const ai::eval::ConfusionMatrix& m) {
    return m.tp + m.fp > 0 ? std::optional(m.precision()) : std::nullopt;
}

nlohmann::json confusionJson(const ai::eval::ConfusionMatrix& m) {
    return {{"tp", m.tp}, {"fp", m.fp}, {"tn", m.tn}, {"fn", m.fn}};
}

// The figures of a scenario (or overall) that are one number each; the keys of the earlier
// versions keep their meaning.
nlohmann::json scoreJson(const ScenarioScore& s) {
    const auto& m = s.matrix;
    nlohmann::json fps = nlohmann::json::array();
    for (const double f : s.fps) fps.push_back(f);
    return {{"scenario", s.scenario},
            {"frames", s.frames},
            {"scored", m.total()},
            {"confusion", confusionJson(m)},
            {"accuracy", m.accuracy()},
            {"precision", m.precision()},
            {"recall", m.recall()},
            {"f1", m.f1()},
            {"failed", s.failed},
            {"unassessed", s.unassessed},
            {"unlabelled", s.unlabelled},
            {"skipped", s.skipped},
            {"truth_frames", s.truth_frames},
            {"unscored_with_truth", s.truth_unscored},
            {"runs", s.runs},
            {"fps", fps},
            {"paper_protocol", s.paperProtocol()},
            {"frame_recall", orNull(frameRecall(m))},
            {"frame_precision", orNull(framePrecision(m))},
            {"hazards", s.hazards_detected.of},
            {"hazard_recall", orNull(s.hazards_detected.value())},
            {"finding_recall", orNull(s.hazards_found.value())},
            {"findings", s.findings_real.of},
            {"finding_precision", orNull(s.findings_real.value())},
            {"position_error_m", orNull(s.position_error_m.median())},
            {"position_errors", s.position_error_m.values.size()},
            {"box_iou", orNull(s.box_iou.mean())},
            {"boxes", s.box_iou.values.size()}};
}

nlohmann::json categoryJson(const CategoryScore& c) {
    const auto& m = c.matrix;
    return {{"frames_scored_in_view", m.tp + m.fn},
            {"confusion", confusionJson(m)},
            {"frame_recall", orNull(frameRecall(m))},
            {"frame_precision", orNull(framePrecision(m))},
            {"f1", m.f1()},
            {"accuracy", m.accuracy()},
            {"hazards", c.hazards_detected.of},
            {"hazard_recall", orNull(c.hazards_detected.value())},
            {"finding_recall", orNull(c.hazards_found.value())},
            {"findings", c.findings_real.of},
            {"finding_precision", orNull(c.findings_real.value())},
            {"position_error_m", orNull(c.position_error_m.median())},
            {"box_iou", orNull(c.box_iou.mean())}};
}

nlohmann::json hazardJson(const HazardScore& h) {
    return {{"category", h.category ? nlohmann::json(core::toString(*h.category)) : nlohmann::json(nullptr)},
            {"frames_in_view", h.frames_in_view},
            {"frames_scored", h.frames.of},
            {"frame_recall", orNull(h.frames.value())},
            {"hazard_recall", orNull(h.detected.value())},
            {"finding_recall", orNull(h.found.value())},
            {"position_error_m", orNull(h.position_error_m.median())},
            {"box_iou", orNull(h.box_iou.mean())}};
}

nlohmann::json categoriesJson(const ScenarioScore& s) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [c, score] : s.categories)
        if (!score.empty()) out[core::toString(c)] = categoryJson(score);
    return out;
}

// The scene's hazards that no run had in view: not scored, not in hazard_recall.
using SceneHazards = std::map<std::string, std::vector<std::string>>;  // by scenario, ids sorted

std::vector<std::string> neverInView(const ScenarioScore& s, const SceneHazards& scene_hazards) {
    std::vector<std::string> out;
    if (auto it = scene_hazards.find(s.scenario); it != scene_hazards.end())
        for (const auto& id : it->second)
            if (!s.hazards.contains(id)) out.push_back(id);
    return out;
}

nlohmann::json sceneJson(const ScenarioScore& s, const SceneHazards& scene_hazards) {
    nlohmann::json j = scoreJson(s);
    j["hazards_never_in_view"] = neverInView(s, scene_hazards);
    j["categories"] = categoriesJson(s);
    j["hazards"] = nlohmann::json::object();
    for (const auto& [id, h] : s.hazards) j["hazards"][id] = hazardJson(h);
    if (const auto paper = ai::eval::paperFrameRecall(s.scenario))
        j["paper"] = {{"frame_recall", paper->pipeline}, {"gpt_4o_frame_recall", paper->gpt_4o}};
    return j;
}

std::string cell(std::optional<double> v, int width, int decimals = 3) {
    char buf[32];
    if (v) std::snprintf(buf, sizeof buf, "%*.*f", width, decimals, *v);
    else std::snprintf(buf, sizeof buf, "%*s", width, "-");
    return buf;
}

std::string percent(std::optional<double> v) {
    if (!v) return "     -  ";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%6.1f %%", *v * 100);
    return buf;
}

void printFrames(const ScenarioScore& s) {
    const auto& m = s.matrix;
    std::printf("%-12s %6d %6d | %4d %4d %4d %4d | %6.3f %6.3f %6.3f %6.3f | %7d %6d %6d %6d\n", s.scenario.c_str(),
                s.frames, m.total(), m.tp, m.fp, m.tn, m.fn, m.accuracy(), m.precision(), m.recall(), m.f1(),
                s.skipped, s.unassessed, s.failed, s.unlabelled);
}

void printHazardsAndFindings(const ScenarioScore& s) {
    std::printf("%-12s %7d %13s | %8d %14s %17s %16s %7s\n", s.scenario.c_str(), s.hazards_detected.of,
                cell(s.hazards_detected.value(), 13).c_str(), s.findings_real.of,
                cell(s.hazards_found.value(), 14).c_str(), cell(s.findings_real.value(), 17).c_str(),
                cell(s.position_error_m.median(), 16, 2).c_str(), cell(s.box_iou.mean(), 7).c_str());
}

void printCategories(const ScenarioScore& s) {
    for (const auto& [c, score] : s.categories) {
        if (score.empty()) continue;
        const auto& m = score.matrix;
        std::printf("%-12s %-12s %14d %4d %4d %4d %12s %15s %13s %14s %17s %16s %7s\n", s.scenario.c_str(),
                    core::toString(c), m.tp + m.fn, m.tp, m.fp, m.fn, cell(frameRecall(m), 12).c_str(),
                    cell(framePrecision(m), 15).c_str(), cell(score.hazards_detected.value(), 13).c_str(),
                    cell(score.hazards_found.value(), 14).c_str(), cell(score.findings_real.value(), 17).c_str(),
                    cell(score.position_error_m.median(), 16, 2).c_str(), cell(score.box_iou.mean(), 7).c_str());
    }
}

void printHazards(const ScenarioScore& s) {
    for (const auto& [id, h] : s.hazards)
        std::printf("%-12s %-8s %-12s %7d %6d %12s %13s %14s %16s %7s\n", s.scenario.c_str(), id.c_str(),
                    h.category ? core::toString(*h.category) : "?", h.frames_in_view, h.frames.of,
                    cell(h.frames.value(), 12).c_str(), cell(h.detected.value(), 13).c_str(),
                    cell(h.found.value(), 14).c_str(), cell(h.position_error_m.median(), 16, 2).c_str(),
                    cell(h.box_iou.mean(), 7).c_str());
}

QString rates(const std::vector<double>& fps) {
    QStringList out;
    for (const double f : fps) out << QString::number(f, 'g', 3);
    return out.join(", ");
}

// What a reader of the figures must know: frames left unscored (and how to score them all,
// as the paper does), a frame rate other than the paper's, hazards of no known category.
QStringList warnings(const ai::eval::EvalReport& report, const std::map<std::string, QString>& scene_problems) {
    QStringList out;
    for (const auto& s : report.scenarios) {
        const QString name = QString::fromStdString(s.scenario);
        if (s.truth_unscored > 0) {
            const QString how = s.simulated
                ? QStringLiteral("sitewalk-cli mission --scene %1 --fps 1 --all-frames --out DIR").arg(name)
                : QStringLiteral("sitewalk-cli analyze VIDEO --fps 1 --all-frames --out DIR");
            out << tr("Warning: %1: %2 of %3 frames with ground truth were not scored (%4 skipped by the frame "
                      "selection as near-duplicates, %5 never assessed, %6 failed); the paper's protocol scores every "
                      "frame. To score every frame at 1 frame per second, run %7 and evaluate that folder.")
                       .arg(name).arg(s.truth_unscored).arg(s.truth_frames).arg(s.skipped).arg(s.unassessed)
                       .arg(s.failed).arg(how);
        }
        if (!s.fps.empty() && (s.fps.size() > 1 || s.fps.front() != 1.0) && s.simulated)
            out << tr("Note: %1 was recorded at %2 frames per second; the paper's protocol is 1 "
                      "(sitewalk-cli mission --fps 1).")
                       .arg(name, rates(s.fps));
        QStringList unknown;
        for (const auto& [id, h] : s.hazards)
            if (!h.category) unknown << QString::fromStdString(id);
        if (!unknown.isEmpty()) {
            const auto problem = scene_problems.find(s.scenario);
            out << tr("Note: %1: the category of hazard(s) %2 is not known (%3); they count as found by a verdict "
                      "or finding of any category and are left out of the per-category figures.")
                       .arg(name, unknown.join(", "),
                            problem != scene_problems.end() && !problem->second.isEmpty()
                                ? problem->second
                                : tr("the scene does not list them"));
        }
    }
    return out;
}

void printText(const ai::eval::EvalReport& report, const SceneHazards& scene_hazards) {
    std::printf("%s\n", qPrintable(tr("Frames: each frame's verdict against the truth, unsafe the positive class "
                                      "(the paper's equations 1-4)")));
    std::printf("%-12s %6s %6s | %4s %4s %4s %4s | %6s %6s %6s %6s | %7s %6s %6s %6s\n", "scenario", "frames", "scored",
                "TP", "FP", "TN", "FN", "acc", "prec", "recall", "F1", "skipped", "unasd", "failed", "nolab");
    for (const auto& s : report.scenarios) printFrames(s);
    printFrames(report.overall);

    std::printf("\n%s\n", qPrintable(tr("Hazards and findings: hazards in view that a frame detects and that a "
                                        "finding reports; findings that are a real hazard; median distance from a "
                                        "finding's place to its hazard (m); mean overlap of B3's boxes with the true "
                                        "ones")));
    std::printf("%-12s %7s %13s | %8s %14s %17s %16s %7s\n", "scenario", "hazards", "hazard_recall", "findings",
                "finding_recall", "finding_precision", "position_error_m", "box_iou");
    for (const auto& s : report.scenarios) printHazardsAndFindings(s);
    printHazardsAndFindings(report.overall);

    std::printf("\n%s\n", qPrintable(tr("Per hazard category (frames: the category in view against verdicts "
                                        "unsafe in that category)")));
    std::printf("%-12s %-12s %14s %4s %4s %4s %12s %15s %13s %14s %17s %16s %7s\n", "scenario", "category", "scored_in_view",
                "TP", "FP", "FN", "frame_recall", "frame_precision", "hazard_recall", "finding_recall",
                "finding_precision", "position_error_m", "box_iou");
    for (const auto& s : report.scenarios) printCategories(s);
    printCategories(report.overall);

    std::printf("\n%s\n", qPrintable(tr("Per hazard (frame_recall: frames showing it, scored, that detect it)")));
    std::printf("%-12s %-8s %-12s %7s %6s %12s %13s %14s %16s %7s\n", "scenario", "hazard", "category", "in_view",
                "scored", "frame_recall", "hazard_recall", "finding_recall", "position_error_m", "box_iou");
    for (const auto& s : report.scenarios) printHazards(s);
    for (const auto& s : report.scenarios) {
        QStringList never;
        for (const auto& id : neverInView(s, scene_hazards)) never << QString::fromStdString(id);
        if (!never.isEmpty())
            std::printf("%s\n", qPrintable(tr("%1: never in view, so not scored: %2")
                                               .arg(QString::fromStdString(s.scenario), never.join(", "))));
    }

    bool any_paper = false;
    for (const auto& s : report.scenarios) any_paper = any_paper || ai::eval::paperFrameRecall(s.scenario);
    if (any_paper) {
        std::printf("\n%s\n", qPrintable(tr("Frame recall beside the paper's (the paper's figures are quoted from "
                                            "it, not measured here)")));
        std::printf("%-12s %8s %14s %14s\n", "scenario", qPrintable(tr("ours")), qPrintable(tr("paper")),
                    qPrintable(tr("paper, GPT-4o")));
        for (const auto& s : report.scenarios) {
            const auto paper = ai::eval::paperFrameRecall(s.scenario);
            if (!paper) continue;
            std::printf("%-12s %8s %14s %14s\n", s.scenario.c_str(), percent(frameRecall(s.matrix)).c_str(),
                        percent(paper->pipeline).c_str(), percent(paper->gpt_4o).c_str());
        }
    }
}

}  // namespace

int runEval(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(tr("Score inspections against the truth: frame verdicts (confusion matrix, "
                                   "accuracy, precision, recall and F1), hazard categories, hazards, and findings "
                                   "against hazards, per scenario and overall, beside the paper's figures."));
    p.addHelpOption();
    p.addPositionalArgument("DIR", tr("One or more inspection folders."), "DIR [DIR...]");
    p.addOption({"labels", tr("A CSV file 'frame,label' (frame index or image file name; safe|unsafe) used "
                              "as the truth where given."), "FILE"});
    p.addOption({"use-overrides", tr("Use the inspector's override of a frame as its truth label.")});
    p.addOption({"json", tr("Print JSON.")});
    p.process(QStringList{"sitewalk-cli eval"} + args);
    const QStringList dirs = p.positionalArguments();
    if (dirs.isEmpty()) {
        std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli eval: give one or more inspection folders. See --help.")));
        return 2;
    }
    ai::eval::EvalOptions options;
    options.use_overrides = p.isSet("use-overrides");
    try {
        if (p.isSet("labels")) options.labels = ai::eval::loadLabelsCsv(p.value("labels").toStdString());
    } catch (const ai::eval::LabelsError& e) {
        std::fprintf(stderr, "sitewalk-cli eval: %s\n", e.what());
        return 1;
    }
    std::vector<ScenarioScore> runs;
    std::map<std::string, SceneCatalogue> catalogues;  // by scene id and file, read once
    std::map<std::string, QString> scene_problems;     // by scenario
    SceneHazards scene_hazards;
    for (const QString& dir : dirs) {
        try {
            auto store = core::InspectionStore::open(dir.toStdString(), core::InspectionStore::Mode::ReadOnly);
            const auto inspection = ai::eval::collectInspection(*store, options);
            const auto info = store->info();
            const std::string key = info.source + '\n' + info.settings_json;
            auto it = catalogues.find(key);
            if (it == catalogues.end()) it = catalogues.emplace(key, loadCatalogue(info)).first;
            if (!it->second.problem.isEmpty()) scene_problems[inspection.scenario] = it->second.problem;
            auto& ids = scene_hazards[inspection.scenario];
            for (const auto& [id, category] : it->second.categories)
                if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
            std::sort(ids.begin(), ids.end());
            runs.push_back(ai::eval::scoreInspection(inspection, it->second.categories));
        } catch (const core::StoreError& e) {
            std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli eval: cannot open %1: %2")
                                                        .arg(dir, QString::fromUtf8(e.what()))));
            return 1;
        }
    }
    const auto report = ai::eval::buildReport(runs);
    const QStringList notes = warnings(report, scene_problems);
    if (p.isSet("json")) {
        nlohmann::json j{{"positive_class", "unsafe"},
                         {"truth", options.use_overrides ? "overrides, then labels, then ground truth"
                                                         : (options.labels ? "labels, then ground truth" : "ground truth")},
                         {"scenarios", nlohmann::json::array()},
                         {"scenes", nlohmann::json::object()},
                         {"overall", scoreJson(report.overall)},
                         {"warnings", nlohmann::json::array()}};
        j["overall"]["categories"] = categoriesJson(report.overall);
        for (const auto& s : report.scenarios) {
            j["scenarios"].push_back(scoreJson(s));
            j["scenes"][s.scenario] = sceneJson(s, scene_hazards);
        }
        for (const QString& n : notes) j["warnings"].push_back(n.toStdString());
        std::printf("%s\n", jsonOutput(j).c_str());
    } else {
        printText(report, scene_hazards);
        const auto& o = report.overall;
        if (o.matrix.total() == 0 && o.unassessed + o.skipped + o.failed == o.frames)
            std::printf("%s\n", qPrintable(tr("No frame could be scored: no frame has a verdict yet. Run the AI "
                                              "analysis first (sitewalk-cli analyze, or mission without --no-ai).")));
        else if (o.matrix.total() == 0)
            std::printf("%s\n", qPrintable(tr("No frame could be scored: the assessed frames have no truth label. "
                                              "Give a labels file with --labels.")));
        if (!notes.isEmpty()) std::printf("\n");
        for (const QString& n : notes) std::printf("%s\n", qPrintable(n));
    }
    return 0;
}

}  // namespace sitewalk::cli
