#pragma once
// `sitewalk-cli bench <name> [--json]`: benchmarks that print their figures. Each one is a
// function in its own bench_<name>.cpp, listed in bench.cpp.
#include <QStringList>

namespace sitewalk::cli {

struct Bench {
    const char* name;
    const char* summary;
    int (*run)(const QStringList& args);
};

// Benchmarks (keep in the order of bench.cpp).
int benchRetrieval(const QStringList& args);
int benchSelection(const QStringList& args);
int benchPlan(const QStringList& args);
int benchSlam(const QStringList& args);
int benchPipeline(const QStringList& args);
int benchSim(const QStringList& args);
int benchExport(const QStringList& args);
int benchGo2(const QStringList& args);

}  // namespace sitewalk::cli
