#pragma once
// `sitewalk-bench <name> [--json]`: benchmarks that print their figures. Each one is a
// function in its own bench_<name>.cpp, listed in main.cpp.
#include <QStringList>
#include <optional>

class QCommandLineParser;

namespace sitewalk::bench {

struct Bench {
    const char* name;
    const char* summary;
    int (*run)(const QStringList& args);
};

// Reads a benchmark's options from `args` (what follows its name). Returns the exit code when
// the benchmark must not run: 0 after printing its help ("Usage: sitewalk-bench <name> ..."),
// 2 after saying which option is wrong.
std::optional<int> readOptions(QCommandLineParser& parser, const char* name, const QStringList& args);

// Benchmarks (keep in the order of main.cpp).
int benchRetrieval(const QStringList& args);
int benchSelection(const QStringList& args);
int benchPlan(const QStringList& args);
int benchSlam(const QStringList& args);
int benchPipeline(const QStringList& args);
int benchSim(const QStringList& args);
int benchExport(const QStringList& args);
int benchGo2(const QStringList& args);

}  // namespace sitewalk::bench
