// sitewalk-cli info DIR [--json]: what an inspection holds, and whether its database is sound.
#include <QCommandLineParser>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/cli/cli_text.hpp"
#include "app/cli/command.hpp"
#include "core/store/inspection_store.hpp"

namespace sitewalk::cli {

int runInfo(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(tr("Show an inspection's summary and check its database."));
    p.addHelpOption();
    p.addPositionalArgument("DIR", tr("The inspection folder."));
    p.addOption({"json", tr("Print the summary as JSON.")});
    p.process(QStringList{"sitewalk-cli info"} + args);
    if (p.positionalArguments().size() != 1) {
        std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli info: give one inspection folder. See --help.")));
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
            unsafe += a.label == core::SafetyLabel::Unsafe;
            failed += a.status == core::AssessmentStatus::Failed;
        }
        nlohmann::json j{{"uuid", info.uuid},
                         {"site", info.site},
                         {"source_kind", core::toString(info.source_kind)},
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
            std::printf("%s\n", jsonOutput(j).c_str());
        } else {
            const auto q = [](const std::string& v) { return QString::fromStdString(v); };
            std::printf("%s\n", qPrintable(tr("Inspection %1\n  site: %2\n  source: %3 (%4)\n  frames: %5, assessed %6, "
                                              "unsafe %7, failed %8\n  findings: %9")
                                               .arg(q(info.uuid), q(info.site), q(info.source), q(core::toString(info.source_kind)))
                                               .arg(store->frameCount())
                                               .arg(assessments.size())
                                               .arg(unsafe)
                                               .arg(failed)
                                               .arg(findings)));
            std::printf("  %s\n", qPrintable(tr("database: %1").arg(q(integrity))));
        }
        return 0;
    } catch (const core::StoreError& e) {
        std::fprintf(stderr, "sitewalk-cli info: %s\n", e.what());
        return 1;
    }
}

}  // namespace sitewalk::cli
