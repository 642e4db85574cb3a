// sitewalk-cli export DIR --format pdf|html|md|json|csv|bcf|mcap --out FILE
// sitewalk-cli export DIR --format las|ply|pcd|rosmap|png --out FILE (the inspection's maps)
// sitewalk-cli import FILE.json --out DIR
#include <QCommandLineParser>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "app/cli/cli_text.hpp"
#include "app/cli/command.hpp"
#include "core/review/exporter.hpp"
#include "core/review/json_import.hpp"
#include "core/review/map_export.hpp"
#include "app/common/user_paths.hpp"
#include "core/review/site_standing.hpp"
#include "core/store/inspection_store.hpp"
#include "core/store/site_store.hpp"

namespace sitewalk::cli {
namespace {

// "Exporting  42%" on one line of stderr, redrawn in place on a terminal.
core::review::ProgressFn progressPrinter(const QString& verb, bool quiet) {
    if (quiet) return {};
    return [verb = verb.toStdString(), last = -1](int done, int total) mutable {
        const int pct = total > 0 ? 100 * done / total : 100;
        if (pct != last) {
            std::fprintf(stderr, "\r%s %3d%%", verb.c_str(), pct);
            if (pct >= 100) std::fprintf(stderr, "\n");
            last = pct;
        }
        return true;
    };
}

// The most `import` reads: far more than an export of a long walk with its images holds.
constexpr std::uintmax_t kMaxImportBytes = std::uintmax_t{4} << 30;

// Reads the export to import into `text`; the message for the user when it cannot ("" when it did).
// Only a regular file is read, and only up to its size: a folder made the stream throw, and
// /dev/zero was read until memory ran out.
QString readImportFile(const std::string& file, std::string& text) {
    namespace fs = std::filesystem;
    const QString name = QString::fromStdString(file);
    const QString what_to_give = tr("Give the JSON file that sitewalk-cli export --format json wrote.");
    std::error_code ec;
    const auto status = fs::status(file, ec);
    if (fs::is_directory(status))
        return tr("sitewalk-cli import: %1 is a folder, not an export.").arg(name) + " " + what_to_give;
    if (fs::exists(status) && !fs::is_regular_file(status))
        return tr("sitewalk-cli import: %1 is not a file but a device, pipe or socket.").arg(name) + " " + what_to_give;
    const auto size = fs::file_size(file, ec);
    std::ifstream in(file, std::ios::binary);
    if (ec || !in) return tr("sitewalk-cli import: cannot read %1.").arg(name);
    if (size > kMaxImportBytes)
        return tr("sitewalk-cli import: %1 is larger than 4 GB, more than an export holds.").arg(name) + " " + what_to_give;
    text.resize(static_cast<std::size_t>(size));
    in.read(text.data(), static_cast<std::streamsize>(size));
    if (in.bad()) return tr("sitewalk-cli import: cannot read %1.").arg(name);
    text.resize(static_cast<std::size_t>(in.gcount()));
    return {};
}

}  // namespace

namespace {

// A site's visit: where it stands in the site's register, for the report's summary. Nothing
// when the inspection is no site's visit or the user's site store is not there.
std::optional<core::review::SiteStanding> siteStandingOf(const std::filesystem::path& dir) {
    try {
        const auto inspection = core::InspectionStore::open(dir, core::InspectionStore::Mode::ReadOnly);
        const auto visit = inspection->siteVisit();
        const std::filesystem::path sites_dir = app::defaultSitesDir().toStdString();
        std::error_code ec;
        if (!visit || !std::filesystem::exists(sites_dir / core::SiteStore::kDatabaseName, ec)) return std::nullopt;
        const auto sites = core::SiteStore::open(sites_dir);
        return core::review::siteStanding(*sites, inspection->info().uuid);
    } catch (const core::StoreError&) {
        return std::nullopt;  // the export says what is wrong with the inspection itself
    }
}

}  // namespace

int runExport(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(tr("Export an inspection as a report (pdf, html, md), a checklist (csv), "
                                "its full trace (json), issues for BIM tools (bcf, a BCF 2.1 .bcfzip) or a "
                                "recording for Foxglove (mcap); or its map: the LiDAR points (las, ply, pcd) "
                                "or the floor plan (rosmap: .yaml + .pgm for ROS/Nav2; png: with a .pgw world file)."));
    p.addHelpOption();
    p.addPositionalArgument("DIR", tr("The inspection folder."));
    p.addOption({"format", tr("pdf, html, md, json, csv, bcf, mcap, las, ply, pcd, rosmap or png "
                              "(default: from the --out extension)."), "FORMAT"});
    p.addOption({"out", tr("The file to write."), "FILE"});
    p.addOption({"no-images", tr("JSON only: leave the frame images out (the file can't restore frames).")});
    p.addOption({"frame-table", tr("PDF only: add the table of every frame as an appendix.")});
    p.addOption({"quiet", tr("No progress on stderr.")});
    p.process(QStringList{"sitewalk-cli export"} + args);
    if (p.positionalArguments().size() != 1 || !p.isSet("out")) {
        std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli export: give one inspection folder and --out FILE. See --help.")));
        return 2;
    }
    std::string fmt = p.value("format").toStdString();
    const std::filesystem::path out = p.value("out").toStdString();
    if (fmt.empty() && out.has_extension()) fmt = out.extension().string().substr(1);
    const auto format = core::review::parseExportFormat(fmt);
    const auto map_format = format ? std::nullopt : core::review::parseMapFormat(fmt);
    if (!format && !map_format) {
        std::fprintf(stderr, "%s\n",
                     qPrintable(tr("sitewalk-cli export: unknown format '%1'. Use pdf, html, md, json, csv, bcf or mcap, "
                                   "or for the map las, ply, pcd, rosmap or png.")
                                    .arg(QString::fromStdString(fmt))));
        return 2;
    }
    auto wrote = [&](const std::filesystem::path& file) {
        if (!p.isSet("quiet"))
            std::fprintf(stderr, "%s\n",
                         qPrintable(tr("Wrote %1 (%2 bytes)")
                                        .arg(QString::fromStdString(file.string()))
                                        .arg(static_cast<qulonglong>(std::filesystem::file_size(file)))));
    };
    if (map_format) {
        try {
            for (const auto& file : core::review::exportMap(p.positionalArguments()[0].toStdString(), *map_format, out))
                wrote(file);
            return 0;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "sitewalk-cli export: %s\n", e.what());
            return 1;
        }
    }
    try {
        core::review::ExportOptions options;
        options.embed_images = !p.isSet("no-images");
        options.frame_table = p.isSet("frame-table");
        core::review::exportInspection(p.positionalArguments()[0].toStdString(), *format, out,
                                       progressPrinter(tr("Exporting"), p.isSet("quiet")), options,
                                       siteStandingOf(p.positionalArguments()[0].toStdString()));
        wrote(out);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "\nsitewalk-cli export: %s\n", e.what());
        return 1;
    }
}

int runImport(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(tr("Restore an inspection from its JSON export into a new folder."));
    p.addHelpOption();
    p.addPositionalArgument("FILE", tr("The JSON export (sitewalk-cli export --format json)."));
    p.addOption({"out", tr("The new inspection folder (absent or empty)."), "DIR"});
    p.addOption({"quiet", tr("No progress on stderr.")});
    p.process(QStringList{"sitewalk-cli import"} + args);
    if (p.positionalArguments().size() != 1 || !p.isSet("out")) {
        std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli import: give one JSON file and --out DIR. See --help.")));
        return 2;
    }
    const std::string file = p.positionalArguments()[0].toStdString();
    std::string text;
    if (const QString problem = readImportFile(file, text); !problem.isEmpty()) {
        std::fprintf(stderr, "%s\n", qPrintable(problem));
        return 1;
    }
    try {
        auto store = core::review::importJson(text, p.value("out").toStdString(),
                                              progressPrinter(tr("Importing"), p.isSet("quiet")));
        if (!p.isSet("quiet"))
            std::fprintf(stderr, "%s\n",
                         qPrintable(tr("Imported %1 frames and %2 findings into %3")
                                        .arg(store->frameCount())
                                        .arg(store->findings().size())
                                        .arg(QString::fromStdString(store->dir().string()))));
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "\nsitewalk-cli import: %s\n", e.what());
        return 1;
    }
}

}  // namespace sitewalk::cli
