#include "app/cli/command.hpp"

#include <QtGlobal>

namespace sitewalk::cli {

std::span<const Command> commands() {
    static const Command table[] = {
        {"info", QT_TRANSLATE_NOOP("sitewalk::cli", "Show an inspection's summary and check its database"), runInfo},
        {"paths", QT_TRANSLATE_NOOP("sitewalk::cli", "Show where SiteWalk keeps its data and yours"), runPaths},
        {"export", QT_TRANSLATE_NOOP("sitewalk::cli", "Export an inspection: pdf, html, md, csv, json, bcf or mcap; its map: las, ply, pcd, rosmap or png"), runExport},
        {"import", QT_TRANSLATE_NOOP("sitewalk::cli", "Restore an inspection from its JSON export"), runImport},
        {"retrieve", QT_TRANSLATE_NOOP("sitewalk::cli", "Show the regulation clauses a hazard description retrieves"), runRetrieve},
        {"eval", QT_TRANSLATE_NOOP("sitewalk::cli", "Score verdicts, hazards and findings against the truth, beside the paper's figures"), runEval},
        {"analyze", QT_TRANSLATE_NOOP("sitewalk::cli", "Analyse a video with the four AI stages on local Ollama"), runAnalyze},
        {"mission", QT_TRANSLATE_NOOP("sitewalk::cli", "Run an inspection walk on the simulator and store its frames"), runMission},
        {"go2", QT_TRANSLATE_NOOP("sitewalk::cli", "Connect to a Unitree Go2 over DDS: state, LiDAR, camera, one command"), runGo2},
        {"site", QT_TRANSLATE_NOOP("sitewalk::cli", "Sites walked again and again: list, show, create, the hazard register, decisions"), runSite},
        {"patrol", QT_TRANSLATE_NOOP("sitewalk::cli", "Run a site's patrol schedule on the simulator with a simulated clock"), runPatrol},
        {"webhook", QT_TRANSLATE_NOOP("sitewalk::cli", "Send an inspection's events, signed, to a URL: set, clear, status, send"), runWebhook},
        {"servers", QT_TRANSLATE_NOOP("sitewalk::cli", "The model servers the analysis uses, and their API keys: list, key"), runServers},
        {"dataset", QT_TRANSLATE_NOOP("sitewalk::cli", "Write a simulated walk as a SLAM sequence (KITTI-style, TUM poses)"), runDataset},
        {"slam", QT_TRANSLATE_NOOP("sitewalk::cli", "Run SLAM on a sequence (KITTI-style or PCD + TUM) and print ATE/RTE"), runSlam},
    };
    return table;
}

}  // namespace sitewalk::cli
