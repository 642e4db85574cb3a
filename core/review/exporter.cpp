#include "core/review/exporter.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/review/bcf_export.hpp"
#include "core/review/json_export.hpp"
#include "core/review/mcap_export.hpp"
#include "core/review/report_exporters.hpp"

namespace sitewalk::core::review {

std::optional<ExportFormat> parseExportFormat(std::string_view n) {
    if (n == "pdf") return ExportFormat::Pdf;
    if (n == "html" || n == "htm") return ExportFormat::Html;
    if (n == "md" || n == "markdown") return ExportFormat::Markdown;
    if (n == "json") return ExportFormat::Json;
    if (n == "csv") return ExportFormat::Csv;
    if (n == "bcf" || n == "bcfzip") return ExportFormat::Bcf;
    if (n == "mcap") return ExportFormat::Mcap;
    return std::nullopt;
}

const char* formatName(ExportFormat f) {
    switch (f) {
        case ExportFormat::Pdf: return "pdf";
        case ExportFormat::Html: return "html";
        case ExportFormat::Markdown: return "md";
        case ExportFormat::Json: return "json";
        case ExportFormat::Csv: return "csv";
        case ExportFormat::Bcf: return "bcf";
        case ExportFormat::Mcap: return "mcap";
    }
    return "";
}

const char* formatExtension(ExportFormat f) {
    switch (f) {
        case ExportFormat::Pdf: return ".pdf";
        case ExportFormat::Html: return ".html";
        case ExportFormat::Markdown: return ".md";
        case ExportFormat::Json: return ".json";
        case ExportFormat::Csv: return ".csv";
        case ExportFormat::Bcf: return ".bcfzip";
        case ExportFormat::Mcap: return ".mcap";
    }
    return "";
}

namespace {

// Maps a stage's (done, total) onto [from, to] of the 0..100 scale.
ProgressFn slice(const ProgressFn& progress, int from, int to) {
    if (!progress) return {};
    return [progress, from, to](int done, int total) {
        const int pct = total > 0 ? from + (to - from) * done / total : to;
        return progress(pct, 100);
    };
}

}  // namespace

std::string renderExport(const InspectionSnapshot& s, ExportFormat format, const ProgressFn& progress,
                         const ExportOptions& options) {
    const auto p = slice(progress, 30, 99);
    std::string out;
    switch (format) {
        case ExportFormat::Pdf: out = exportPdf(s, p, options.frame_table); break;
        case ExportFormat::Html: out = exportHtml(s, p); break;
        case ExportFormat::Markdown: out = exportMarkdown(s); break;
        case ExportFormat::Json: out = exportJson(s, {options.embed_images}, p); break;
        case ExportFormat::Csv: out = exportCsv(s); break;
        case ExportFormat::Bcf: out = exportBcf(s, p); break;
        case ExportFormat::Mcap: out = exportMcap(s, p); break;
    }
    if (out.empty()) throw ExportCancelled();
    return out;
}

void exportInspection(const std::filesystem::path& dir, ExportFormat format, const std::filesystem::path& out,
                      const ProgressFn& progress, const ExportOptions& options, const std::optional<SiteStanding>& site) {
    bool cancelled = false;
    ProgressFn p;
    if (progress) {
        p = [&](int done, int total) {
            if (!progress(done, total)) cancelled = true;
            return !cancelled;
        };
    }
    auto store = InspectionStore::open(dir, InspectionStore::Mode::ReadOnly);
    if (p && !p(0, 100)) throw ExportCancelled();
    auto snapshot = loadSnapshot(*store, slice(p, 0, 30));
    snapshot.site = site;
    store.reset();
    if (cancelled) throw ExportCancelled();
    const std::string bytes = renderExport(snapshot, format, p, options);

    writeFileWhole(out, bytes);
    if (progress) progress(100, 100);
}

void writeFileWhole(const std::filesystem::path& out, std::string_view bytes) {
    // Whole file or nothing: write beside the target, then rename over it.
    const std::filesystem::path tmp = out.string() + ".partial";
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw ExportError("Cannot write " + out.string() + ": " + std::strerror(errno) + ". Choose another folder.");
    const std::size_t written = std::fwrite(bytes.data(), 1, bytes.size(), f);
    const int err = errno;
    if (std::fclose(f) != 0 || written != bytes.size()) {
        std::remove(tmp.c_str());
        throw ExportError("Could not write " + out.string() + " (" + std::strerror(err) +
                          "). Check the free space and try again.");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, out, ec);
    if (ec) {
        std::remove(tmp.c_str());
        throw ExportError("Could not write " + out.string() + ": " + ec.message());
    }
}

}  // namespace sitewalk::core::review
