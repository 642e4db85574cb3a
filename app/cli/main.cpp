// sitewalk-cli: SiteWalk without a window, for missions, analysis, evaluation and export.
#include <QCoreApplication>
#include <cstdio>
#include <cstring>

#include "app/cli/command.hpp"
#include "app/version.hpp"

using sitewalk::cli::commands;

static void printHelp() {
    std::printf("Usage: sitewalk-cli <command> [options]\n\n"
                "SiteWalk %s: construction-site safety inspection with a Unitree Go2,\n"
                "headless. Everything runs on this machine.\n\nCommands:\n",
                sitewalk::app::kVersion);
    for (const auto& c : commands()) std::printf("  %-10s %s\n", c.name, c.summary);
    std::printf("\nRun 'sitewalk-cli <command> --help' for a command's options.\n"
                "Options:\n  -h, --help     Show this help\n  -v, --version  Show the version\n");
}

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName("sitewalk");
    QCoreApplication::setOrganizationName("SiteWalk");
    QCoreApplication::setApplicationVersion(sitewalk::app::kVersion);

    const QStringList all = app.arguments();
    if (all.size() < 2 || all[1] == "-h" || all[1] == "--help" || all[1] == "help") {
        printHelp();
        return all.size() < 2 ? 2 : 0;
    }
    if (all[1] == "-v" || all[1] == "--version") {
        std::printf("sitewalk-cli %s (%s)\n", sitewalk::app::kVersion, sitewalk::app::kGitHash);
        return 0;
    }
    const QByteArray name = all[1].toUtf8();
    for (const auto& c : commands()) {
        if (std::strcmp(c.name, name.constData()) == 0) return c.run(all.mid(2));
    }
    std::fprintf(stderr, "sitewalk-cli: unknown command '%s'. Run 'sitewalk-cli --help' for the list.\n",
                 name.constData());
    return 2;
}
