// sitewalk-cli info DIR [--json]: what an inspection holds, and whether its database is sound.
#include <QCommandLineParser>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/cli/command.hpp"
#include "core/store/inspection_store.hpp"

namespace sitewalk::cli {

int runInfo(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription("Show an inspection's summary and check its database.");
    p.addHelpOption();
    p.addPositionalArgument("DIR", "The inspection folder.");
    p.addOption({"json", "Print the summary as JSON."});
    p.process(QStringList{"sitewalk-cli info"} + args);
    if (p.positionalArguments().size() != 1) {
        std::fprintf(stderr, "sitewalk-cli info: give one inspection folder. See --help.\n");
        return 2;
    }
    try {
        auto store = core::InspectionStore::open(p.positionalArguments()[0].toStdString(),
                                                 core::InspectionStore::Mode::ReadOnly);
        const auto info = store->info();
        const auto assessments = store->latestAssessments();
        const std::size_t findings = store->findings().size();
        const std::string integrity = store->integrityCheck();
        int unsafe = 0, failed = 0;
        for (const auto& a : assessments) {
            unsafe += a.label == "unsafe";
            failed += a.status == "failed";
        }
        nlohmann::json j{{"uuid", info.uuid},
                         {"site", info.site},
                         {"source_kind", info.source_kind},
                         {"source", info.source},
                         {"robot", info.robot},
                         {"schema_version", store->schemaVersion()},
                         {"frames", store->frameCount()},
                         {"assessed", assessments.size()},
                         {"unsafe", unsafe},
                         {"failed", failed},
                         {"findings", findings},
                         {"model_calls", store->modelCalls().size()},
                         {"integrity", integrity}};
        if (p.isSet("json")) {
            std::printf("%s\n", j.dump(2).c_str());
        } else {
            std::printf("Inspection %s\n  site: %s\n  source: %s (%s)\n  frames: %d, assessed %zu, "
                        "unsafe %d, failed %d\n  findings: %zu\n  database: %s\n",
                        info.uuid.c_str(), info.site.c_str(), info.source.c_str(),
                        info.source_kind.c_str(), store->frameCount(), assessments.size(), unsafe,
                        failed, findings, integrity.c_str());
        }
        return 0;
    } catch (const core::StoreError& e) {
        std::fprintf(stderr, "sitewalk-cli info: %s\n", e.what());
        return 1;
    }
}

}  // namespace sitewalk::cli
