// sitewalk-bench: SiteWalk's benchmarks, a program of their own (built and tested, not
// installed). `sitewalk-bench <name> [options]` runs the benchmark of that name.
#include <QCoreApplication>
#include <cstdio>
#include <cstring>
#include <span>

#include "app/common/program_language.hpp"
#include "app/version.hpp"
#include "bench/bench.hpp"
#include "bench/bench_text.hpp"

namespace sitewalk::bench {
namespace {

std::span<const Bench> benches() {
    static const Bench table[] = {
        {"retrieval", QT_TRANSLATE_NOOP("sitewalk::bench", "Recall@5 and latency of regulation retrieval (query set)"), benchRetrieval},
        {"selection", QT_TRANSLATE_NOOP("sitewalk::bench", "Frame selection on scenes A/B/C: VLM calls saved, hazards kept"), benchSelection},
        {"plan", QT_TRANSLATE_NOOP("sitewalk::bench", "Global planner time (Dijkstra, A*) on 1000x1000 and 2000x2000 grids"), benchPlan},
        {"slam", QT_TRANSLATE_NOOP("sitewalk::bench", "SLAM accuracy and cost on the simulator sequences, PCL GICP as baseline"), benchSlam},
        {"pipeline", QT_TRANSLATE_NOOP("sitewalk::bench", "AI pipeline overhead per frame and throughput (fake Ollama)"), benchPipeline},
        {"sim", QT_TRANSLATE_NOOP("sitewalk::bench", "Simulator speed: LiDAR 10 Hz + camera 2 fps on one core (sim s per wall s)"), benchSim},
        {"export", QT_TRANSLATE_NOOP("sitewalk::bench", "Report export time and size (PDF, HTML, JSON ...) and the JSON round trip"), benchExport},
        {"go2", QT_TRANSLATE_NOOP("sitewalk::bench", "PointCloud2 decoding speed for the Go2 LiDAR layouts (30k-point sweeps)"), benchGo2},
    };
    return table;
}

void printHelp(std::FILE* to) {
    std::fprintf(to, "%s\n\n%s\n\n%s\n", qPrintable(tr("Usage: sitewalk-bench <name> [--json] [options]")),
                 qPrintable(tr("SiteWalk %1's benchmarks: each prints its figures, --json for machines.")
                                .arg(QString::fromLatin1(app::kVersion))),
                 qPrintable(tr("Benchmarks:")));
    for (const auto& b : benches()) std::fprintf(to, "  %-10s %s\n", b.name, qPrintable(tr(b.summary)));
    std::fprintf(to, "\n%s\n%s\n  -h, --help     %s\n  -v, --version  %s\n",
                 qPrintable(tr("Run 'sitewalk-bench <name> --help' for a benchmark's options.")),
                 qPrintable(tr("Options:")), qPrintable(tr("Show this help")), qPrintable(tr("Show the version")));
    std::fprintf(to, "%s\n", qPrintable(tr("Language: set SITEWALK_LANG=es for Spanish, en for English (default: the system's).")));
}

QString unknownBench(const QString& name) { return tr("sitewalk-bench: no benchmark named '%1'.").arg(name); }

}  // namespace
}  // namespace sitewalk::bench

int main(int argc, char** argv) {
    using sitewalk::bench::benches;
    using sitewalk::bench::printHelp;
    using sitewalk::bench::unknownBench;
    QCoreApplication app(argc, argv);
    // The same names as the programs, so a bench reads and writes where they do.
    QCoreApplication::setApplicationName("sitewalk");
    QCoreApplication::setOrganizationName("SiteWalk");
    QCoreApplication::setApplicationVersion(sitewalk::app::kVersion);
    sitewalk::app::installProgramTranslator(app, QStringLiteral("sitewalk_bench"), "sitewalk-bench");

    const QStringList all = app.arguments();
    if (all.size() < 2 || all[1] == "-h" || all[1] == "--help" || all[1] == "help") {
        printHelp(all.size() < 2 ? stderr : stdout);
        return all.size() < 2 ? 2 : 0;
    }
    if (all[1] == "-v" || all[1] == "--version") {
        std::printf("sitewalk-bench %s (%s)\n", sitewalk::app::kVersion, sitewalk::app::kGitHash);
        return 0;
    }
    const QByteArray name = all[1].toUtf8();
    for (const auto& b : benches())
        if (std::strcmp(b.name, name.constData()) == 0) return b.run(all.mid(2));
    std::fprintf(stderr, "%s\n\n", qPrintable(unknownBench(all[1])));
    printHelp(stderr);
    return 2;
}
