#pragma once
// Exports an inspection to a file in one of the formats. Opens its own read-only store,
// so it may run on any thread (the GUI runs it through QtConcurrent).
#include <filesystem>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/review/inspection_snapshot.hpp"

namespace sitewalk::core::review {

enum class ExportFormat { Pdf, Html, Markdown, Json, Csv, Bcf, Mcap };
// Every format, in the order the console offers them (what inspectors use most first).
inline constexpr ExportFormat kExportFormats[] = {ExportFormat::Pdf, ExportFormat::Html, ExportFormat::Markdown,
                                                  ExportFormat::Csv, ExportFormat::Json, ExportFormat::Bcf,
                                                  ExportFormat::Mcap};
inline constexpr int kExportFormatCount = static_cast<int>(std::size(kExportFormats));

// "pdf" | "html" | "md" (or "markdown") | "json" | "csv" | "bcf" (or "bcfzip", its file's
// extension) | "mcap" (a recording for Foxglove); nullopt for anything else. The maps have
// formats of their own (map_export.hpp).
std::optional<ExportFormat> parseExportFormat(std::string_view name);
const char* formatName(ExportFormat f);       // "pdf", "html", "md", "json", "csv", "bcf", "mcap"
const char* formatExtension(ExportFormat f);  // ".pdf" ... ".bcfzip", ".mcap"

struct ExportOptions {
    bool embed_images = true;  // JSON only: frame images as base64
    bool frame_table = false;  // PDF only: the per-frame table as an appendix (JSON always has it)
};

class ExportError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};
class ExportCancelled : public ExportError {
public:
    ExportCancelled() : ExportError("The export was cancelled.") {}
};

// The file's bytes. `progress` goes from 0 to 100; returning false cancels (throws
// ExportCancelled).
std::string renderExport(const InspectionSnapshot& s, ExportFormat format, const ProgressFn& progress = {},
                         const ExportOptions& options = {});

// Reads the inspection in `inspection_dir` and writes `out` whole or not at all
// (a temporary file renamed into place). Throws StoreError or ExportError.
// `site`: a site's visit, where it stands in the register (site_standing.hpp), for the summary.
void exportInspection(const std::filesystem::path& inspection_dir, ExportFormat format,
                      const std::filesystem::path& out, const ProgressFn& progress = {},
                      const ExportOptions& options = {}, const std::optional<SiteStanding>& site = std::nullopt);

// Writes `bytes` to `out` whole or not at all (a temporary file beside it, renamed into
// place). Throws ExportError saying what to do.
void writeFileWhole(const std::filesystem::path& out, std::string_view bytes);

}  // namespace sitewalk::core::review
