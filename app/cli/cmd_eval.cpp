// sitewalk-cli eval DIR [DIR...] [--labels labels.csv] [--use-overrides] [--json]: frame-level
// confusion matrix, accuracy, precision, recall and F1 (paper section 5, equations 1-4) per
// scenario and overall, against the simulator's ground truth or a labels file.
#include <QCommandLineParser>
#include <QCoreApplication>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "ai/eval/inspection_eval.hpp"
#include "app/cli/cli_text.hpp"
#include "app/cli/command.hpp"

namespace sitewalk::cli {

namespace {


nlohmann::json scoreJson(const ai::eval::ScenarioScore& s) {
    const auto& m = s.matrix;
    return {{"scenario", s.scenario},
            {"frames", s.frames},
            {"scored", m.total()},
            {"confusion", {{"tp", m.tp}, {"fp", m.fp}, {"tn", m.tn}, {"fn", m.fn}}},
            {"accuracy", m.accuracy()},
            {"precision", m.precision()},
            {"recall", m.recall()},
            {"f1", m.f1()},
            {"failed", s.failed},
            {"unassessed", s.unassessed},
            {"unlabelled", s.unlabelled}};
}

void printScore(const ai::eval::ScenarioScore& s) {
    const auto& m = s.matrix;
    std::printf("%-12s %6d %6d | %4d %4d %4d %4d | %6.3f %6.3f %6.3f %6.3f | %6d %6d %6d\n", s.scenario.c_str(),
                s.frames, m.total(), m.tp, m.fp, m.tn, m.fn, m.accuracy(), m.precision(), m.recall(), m.f1(),
                s.failed, s.unassessed, s.unlabelled);
}

}  // namespace

int runEval(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(tr("Score inspections' frame verdicts against ground truth: confusion matrix, "
                                   "accuracy, precision, recall and F1, per scenario and overall."));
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
    std::vector<std::pair<std::string, std::vector<ai::eval::FrameOutcome>>> runs;
    for (const QString& dir : dirs) {
        try {
            auto store = core::InspectionStore::open(dir.toStdString(), core::InspectionStore::Mode::ReadOnly);
            runs.emplace_back(ai::eval::scenarioName(*store), ai::eval::collectOutcomes(*store, options));
        } catch (const core::StoreError& e) {
            std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli eval: cannot open %1: %2")
                                                        .arg(dir, QString::fromUtf8(e.what()))));
            return 1;
        }
    }
    const auto report = ai::eval::buildReport(runs);
    if (p.isSet("json")) {
        nlohmann::json j{{"positive_class", "unsafe"},
                         {"truth", options.use_overrides ? "overrides, then labels, then ground truth"
                                                         : (options.labels ? "labels, then ground truth" : "ground truth")},
                         {"scenarios", nlohmann::json::array()},
                         {"overall", scoreJson(report.overall)}};
        for (const auto& s : report.scenarios) j["scenarios"].push_back(scoreJson(s));
        std::printf("%s\n", jsonOutput(j).c_str());
    } else {
        std::printf("%-12s %6s %6s | %4s %4s %4s %4s | %6s %6s %6s %6s | %6s %6s %6s\n", "scenario", "frames", "scored",
                    "TP", "FP", "TN", "FN", "acc", "prec", "recall", "F1", "failed", "unasd", "nolab");
        for (const auto& s : report.scenarios) printScore(s);
        printScore(report.overall);
        const auto& o = report.overall;
        if (o.matrix.total() == 0 && o.unassessed + o.failed == o.frames)
            std::printf("%s\n", qPrintable(tr("No frame could be scored: no frame has a verdict yet. Run the AI "
                                              "analysis first (sitewalk-cli analyze, or mission without --no-ai).")));
        else if (o.matrix.total() == 0)
            std::printf("%s\n", qPrintable(tr("No frame could be scored: the assessed frames have no truth label. "
                                              "Give a labels file with --labels.")));
    }
    return 0;
}

}  // namespace sitewalk::cli
