// sitewalk-cli bench <name>: dispatches to the benchmark of that name.
#include "app/cli/bench.hpp"

#include <cstdio>
#include <cstring>
#include <span>

#include "app/cli/cli_text.hpp"
#include "app/cli/command.hpp"

namespace sitewalk::cli {

static std::span<const Bench> benches() {
    static const Bench table[] = {
        {"retrieval", QT_TRANSLATE_NOOP("sitewalk::cli", "Recall@5 and latency of regulation retrieval (query set)"), benchRetrieval},
        {"selection", QT_TRANSLATE_NOOP("sitewalk::cli", "Frame selection on scenes A/B/C: VLM calls saved, hazards kept"), benchSelection},
        {"plan", QT_TRANSLATE_NOOP("sitewalk::cli", "Global planner time (Dijkstra, A*) on 1000x1000 and 2000x2000 grids"), benchPlan},
        {"slam", QT_TRANSLATE_NOOP("sitewalk::cli", "SLAM accuracy and cost on the simulator sequences, PCL GICP as baseline"), benchSlam},
        {"pipeline", QT_TRANSLATE_NOOP("sitewalk::cli", "AI pipeline overhead per frame and throughput (fake Ollama)"), benchPipeline},
        {"sim", QT_TRANSLATE_NOOP("sitewalk::cli", "Simulator speed: LiDAR 10 Hz + camera 2 fps on one core (sim s per wall s)"), benchSim},
        {"export", QT_TRANSLATE_NOOP("sitewalk::cli", "Report export time and size (PDF, HTML, JSON ...) and the JSON round trip"), benchExport},
        {"go2", QT_TRANSLATE_NOOP("sitewalk::cli", "PointCloud2 decoding speed for the Go2 LiDAR layouts (30k-point sweeps)"), benchGo2},
    };
    return table;
}

int runBench(const QStringList& args) {
    auto list = [] {
        std::printf("%s\n\n%s\n", qPrintable(tr("Usage: sitewalk-cli bench <name> [--json]")), qPrintable(tr("Benchmarks:")));
        for (const auto& b : benches())
            if (b.run) std::printf("  %-10s %s\n", b.name, qPrintable(tr(b.summary)));
    };
    if (args.isEmpty() || args[0] == "--help" || args[0] == "-h") {
        list();
        return args.isEmpty() ? 2 : 0;
    }
    const QByteArray name = args[0].toUtf8();
    for (const auto& b : benches())
        if (b.run && std::strcmp(b.name, name.constData()) == 0) return b.run(args.mid(1));
    std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli bench: no benchmark named '%1'.").arg(args[0])));
    list();
    return 2;
}

}  // namespace sitewalk::cli
