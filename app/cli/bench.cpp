// sitewalk-cli bench <name>: dispatches to the benchmark of that name.
#include "app/cli/bench.hpp"

#include <cstdio>
#include <cstring>
#include <span>

#include "app/cli/command.hpp"

namespace sitewalk::cli {

static std::span<const Bench> benches() {
    static const Bench table[] = {
        {"retrieval", "Recall@5 and latency of regulation retrieval (query set)", benchRetrieval},
        {"selection", "Frame selection on scenes A/B/C: VLM calls saved, hazards kept", benchSelection},
        {"plan", "Global planner time (Dijkstra, A*) on 1000x1000 and 2000x2000 grids", benchPlan},
        {"slam", "SLAM accuracy and cost on the simulator sequences, PCL GICP as baseline", benchSlam},
        {"pipeline", "AI pipeline overhead per frame and throughput (fake Ollama)", benchPipeline},
        {"sim", "Simulator speed: LiDAR 10 Hz + camera 2 fps on one core (sim s per wall s)", benchSim},
        {"export", "Report export time and size (PDF, HTML, JSON ...) and the JSON round trip", benchExport},
        {"go2", "PointCloud2 decoding speed for the Go2 LiDAR layouts (30k-point sweeps)", benchGo2},
    };
    return table;
}

int runBench(const QStringList& args) {
    auto list = [] {
        std::printf("Usage: sitewalk-cli bench <name> [--json]\n\nBenchmarks:\n");
        for (const auto& b : benches())
            if (b.run) std::printf("  %-10s %s\n", b.name, b.summary);
    };
    if (args.isEmpty() || args[0] == "--help" || args[0] == "-h") {
        list();
        return args.isEmpty() ? 2 : 0;
    }
    const QByteArray name = args[0].toUtf8();
    for (const auto& b : benches())
        if (b.run && std::strcmp(b.name, name.constData()) == 0) return b.run(args.mid(1));
    std::fprintf(stderr, "sitewalk-cli bench: no benchmark named '%s'.\n", name.constData());
    list();
    return 2;
}

}  // namespace sitewalk::cli
