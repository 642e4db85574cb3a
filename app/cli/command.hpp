#pragma once
// The CLI's subcommands. Each one is a function in its own cmd_<name>.cpp, listed in
// commands.cpp. `args` holds what follows the subcommand name. Returns the exit code:
// 0 success, 1 the work failed, 2 bad usage.
#include <QStringList>
#include <span>

namespace sitewalk::cli {

struct Command {
    const char* name;
    const char* summary;
    int (*run)(const QStringList& args);
};

std::span<const Command> commands();

// Subcommands (keep in the order of commands.cpp).
int runInfo(const QStringList& args);
int runPaths(const QStringList& args);
int runExport(const QStringList& args);
int runImport(const QStringList& args);
int runRetrieve(const QStringList& args);
int runEval(const QStringList& args);
int runAnalyze(const QStringList& args);
int runMission(const QStringList& args);
int runGo2(const QStringList& args);
int runSite(const QStringList& args);
int runPatrol(const QStringList& args);
int runWebhook(const QStringList& args);
int runServers(const QStringList& args);
int runDataset(const QStringList& args);
int runSlam(const QStringList& args);

}  // namespace sitewalk::cli
