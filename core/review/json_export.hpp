#pragma once
// The full trace of an inspection as one JSON document (schema: EXPORT_SCHEMA.md).
// Ids in the file are the file's own (frame index, finding number, call number), so
// the same inspection always gives the same bytes, wherever it was imported.
#include <string>

#include "core/review/inspection_snapshot.hpp"

namespace sitewalk::core::review {

inline constexpr const char* kJsonSchemaName = "sitewalk.inspection";
inline constexpr int kJsonSchemaVersion = 2;

struct JsonExportOptions {
    bool embed_images = true;  // frame JPEGs as base64 (needed to re-import the frames)
};

std::string exportJson(const InspectionSnapshot& s, const JsonExportOptions& options = {},
                       const ProgressFn& progress = {});

}  // namespace sitewalk::core::review
