#pragma once
// Restores an inspection from its JSON export (EXPORT_SCHEMA.md) into a new folder: the
// same inspection (uuid included), so exporting it again gives the same bytes.
// Runs on the calling thread; the new store is returned open for writing.
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "core/review/inspection_snapshot.hpp"

namespace sitewalk::core::review {

// A file that is not an export we can read, with what to do about it.
class ImportError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// `dir` must be absent or empty. The inspection is built in a hidden folder beside it
// (".<name>.importing") and renamed to `dir` when complete: on any error, or if the process is
// killed, `dir` is left as it was (a leftover hidden folder is removed by the next import).
std::unique_ptr<InspectionStore> importJson(const std::string& json_text,
                                            const std::filesystem::path& dir,
                                            const ProgressFn& progress = {});

}  // namespace sitewalk::core::review
