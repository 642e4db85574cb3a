#include "app/cli/command.hpp"

namespace sitewalk::cli {

std::span<const Command> commands() {
    static const Command table[] = {
        {"info", "Show an inspection's summary and check its database", runInfo},
        {"bench", "Run a benchmark and print its figures (--json)", runBench},
        {"paths", "Show where SiteWalk keeps its data and yours", runPaths},
        {"export", "Export an inspection: pdf, html, md, csv or json", runExport},
        {"import", "Restore an inspection from its JSON export", runImport},
    };
    return table;
}

}  // namespace sitewalk::cli
