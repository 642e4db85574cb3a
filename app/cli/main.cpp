// sitewalk-cli: SiteWalk without a window, for missions, analysis, evaluation and export.
#include <QCoreApplication>
#include <cstdio>
#include <cstring>

#include "app/cli/cli_text.hpp"
#include "app/cli/command.hpp"
#include "app/version.hpp"

namespace sitewalk::cli {
namespace {

void printHelp() {
    std::printf("%s\n\n%s\n\n%s\n", qPrintable(tr("Usage: sitewalk-cli <command> [options]")),
                qPrintable(tr("SiteWalk %1: construction-site safety inspection with a Unitree Go2,\n"
                              "headless. Everything runs on this machine.")
                               .arg(QString::fromLatin1(app::kVersion))),
                qPrintable(tr("Commands:")));
    for (const auto& c : commands()) std::printf("  %-10s %s\n", c.name, qPrintable(tr(c.summary)));
    std::printf("\n%s\n%s\n  -h, --help     %s\n  -v, --version  %s\n",
                qPrintable(tr("Run 'sitewalk-cli <command> --help' for a command's options.")), qPrintable(tr("Options:")),
                qPrintable(tr("Show this help")), qPrintable(tr("Show the version")));
    std::printf("%s\n", qPrintable(tr("Language: set SITEWALK_LANG=es for Spanish, en for English (default: the system's).")));
}

QString unknownCommand(const QString& name) {
    return tr("sitewalk-cli: unknown command '%1'. Run 'sitewalk-cli --help' for the list.").arg(name);
}

// `bench` was a command until the benchmarks became a program of their own.
QString benchMoved(const QStringList& args) {
    const QString rest = args.isEmpty() ? tr("<name>") : args.join(QLatin1Char(' '));
    return tr("sitewalk-cli: the benchmarks are now a program of their own (built with the sources, not "
              "installed): run 'sitewalk-bench %1'.")
        .arg(rest);
}

}  // namespace
}  // namespace sitewalk::cli

using sitewalk::cli::commands;

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName("sitewalk");
    QCoreApplication::setOrganizationName("SiteWalk");
    QCoreApplication::setApplicationVersion(sitewalk::app::kVersion);
    sitewalk::cli::installTranslator(app);

    const QStringList all = app.arguments();
    if (all.size() < 2 || all[1] == "-h" || all[1] == "--help" || all[1] == "help") {
        sitewalk::cli::printHelp();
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
    if (all[1] == "bench") {
        std::fprintf(stderr, "%s\n", qPrintable(sitewalk::cli::benchMoved(all.mid(2))));
        return 2;
    }
    std::fprintf(stderr, "%s\n", qPrintable(sitewalk::cli::unknownCommand(all[1])));
    return 2;
}
