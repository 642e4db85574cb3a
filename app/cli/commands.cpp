#include "app/cli/command.hpp"

namespace sitewalk::cli {

std::span<const Command> commands() {
    static const Command table[] = {
        {"info", "Show an inspection's summary and check its database", runInfo},
        {"bench", "Run a benchmark and print its figures (--json)", runBench},
        {"paths", "Show where SiteWalk keeps its data and yours", runPaths},
        {"export", "Export an inspection: pdf, html, md, csv or json", runExport},
        {"import", "Restore an inspection from its JSON export", runImport},
        {"retrieve", "Show the regulation clauses a hazard description retrieves", runRetrieve},
        {"eval", "Score frame verdicts: confusion matrix, recall, precision, F1", runEval},
        {"analyze", "Analyse a video with the four AI stages on local Ollama", runAnalyze},
        {"mission", "Run an inspection walk on the simulator and store its frames", runMission},
        {"go2", "Connect to a Unitree Go2 over DDS: state, LiDAR, camera, one command", runGo2},
    };
    return table;
}

}  // namespace sitewalk::cli
