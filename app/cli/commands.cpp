#include "app/cli/command.hpp"

namespace sitewalk::cli {

std::span<const Command> commands() {
    static const Command table[] = {
        {"info", "Show an inspection's summary and check its database", runInfo},
        {"bench", "Run a benchmark and print its figures (--json)", runBench},
        {"paths", "Show where SiteWalk keeps its data and yours", runPaths},
    };
    return table;
}

}  // namespace sitewalk::cli
