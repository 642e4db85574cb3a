// sitewalk-cli paths [--json]: where SiteWalk reads its data and keeps the user's.
#include <QCommandLineParser>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/cli/command.hpp"
#include "app/common/user_paths.hpp"
#include "core/types/data_paths.hpp"

namespace sitewalk::cli {

int runPaths(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription("Show where SiteWalk reads its data and keeps yours.");
    p.addHelpOption();
    p.addOption({"json", "Print as JSON."});
    p.process(QStringList{"sitewalk-cli paths"} + args);
    const nlohmann::json j{{"data_dir", core::dataDir().string()},
                           {"inspections_dir", app::defaultInspectionsDir().toStdString()},
                           {"settings_file", app::settingsFile().toStdString()}};
    if (p.isSet("json")) {
        std::printf("%s\n", j.dump(2).c_str());
    } else {
        std::printf("Program data (scenes, prompts, regulations): %s\nInspections: %s\nSettings: %s\n",
                    j["data_dir"].get<std::string>().c_str(), j["inspections_dir"].get<std::string>().c_str(),
                    j["settings_file"].get<std::string>().c_str());
    }
    return 0;
}

}  // namespace sitewalk::cli
