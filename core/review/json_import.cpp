#include "core/review/json_import.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <map>
#include <nlohmann/json.hpp>

#include "core/review/json_export.hpp"
#include "core/review/record_json.hpp"

namespace sitewalk::core::review {
namespace {

[[noreturn]] void fail(const std::string& what) {
    throw ImportError("This file is not a SiteWalk inspection export we can read: " + what + ".");
}

bool has(const Json& j, const char* key) { return j.contains(key) && j[key].is_object(); }

// Writes everything the document holds into `store` (inside one transaction). Each record
// is read by its mapping (record_json.hpp); this only orders them and links them up.
void restore(InspectionStore& store, const Json& root, const ProgressFn& progress) {
    for (const auto& c : listField(root, "clauses")) store.upsertClause(clauseFromJson(c));

    JsonIds ids;
    const auto& frames = listField(root, "frames");
    int done = 0;
    for (const auto& jf : frames) {
        const FrameRecord f = frameFromJson(jf);
        if (ids.frame_id.count(f.index)) fail("frame " + std::to_string(f.index) + " appears twice");
        const auto image = frameImageFromJson(jf);
        ids.frame_id[f.index] = image.empty() ? store.addFrameRecord(f) : store.addFrame(f, image, "jpg");
        if (progress && !progress(++done, static_cast<int>(frames.size()) + 1))
            throw ImportError("The import was cancelled.");
    }

    // The simulator's truth: the "frame_truth" list, or in exports of schema version 1 the
    // frames' own gt_label / gt_hazards (a file holding both: the list wins).
    std::map<int, FrameTruth> truths;  // frame index -> truth
    auto addTruth = [&](const Json& entry) {
        int index = -1;
        FrameTruth t = truthFromJson(entry, ids, index);
        truths[index] = std::move(t);
    };
    for (const auto& jf : frames)
        if (const Json old = oldFrameTruthEntry(jf); !old.is_null()) addTruth(old);
    for (const auto& entry : listField(root, "frame_truth")) addTruth(entry);
    for (const auto& kv : truths) store.setFrameTruth(kv.second);

    for (const auto& c : listField(root, "model_calls")) {
        int ref = 0;
        const ModelCallRecord m = callFromJson(c, ids, ref);
        ids.call_id[ref] = store.addModelCall(m);
    }

    for (const auto& jf : frames) {
        const int index = intField(jf, "index", "a frame");
        const FrameRow frame{ids.frame_id.at(index), index};
        std::optional<Id> caption_id, retrieval_id, rule_set_id;
        if (has(jf, "caption")) caption_id = store.addCaption(captionFromJson(jf["caption"], frame, ids));
        if (has(jf, "retrieval")) retrieval_id = store.addRetrieval(retrievalFromJson(jf["retrieval"], frame, caption_id));
        if (has(jf, "rules"))
            rule_set_id = store.addRuleSet(ruleSetFromJson(jf["rules"], frame, caption_id, retrieval_id, ids));
        if (has(jf, "assessment")) {
            // The stored rules in the order the export lists them (unsafe first, by position).
            std::vector<Id> rule_ids;
            if (const auto stored = store.latestRuleSet(frame.id))
                for (const auto& r : stored->rules) rule_ids.push_back(r.id);
            store.addAssessment(assessmentFromJson(jf["assessment"], frame, rule_set_id, rule_ids, ids));
        }
        // The audit log below already records this override; don't log it twice.
        if (has(jf, "override")) store.setOverride(overrideFromJson(jf["override"], frame), /*log_edit=*/false);
        if (has(jf, "skip")) {
            const FrameSkip skip = skipFromJson(jf["skip"], frame);
            store.markSkipped(skip.frame_id, skip.reason, skip.at);
        }
    }

    if (has(root, "report")) ids.report_id = store.addReport(reportFromJson(root["report"], ids));

    for (const auto& jf : listField(root, "findings")) {
        int number = 0;
        const FindingRecord f = findingFromJson(jf, ids, number);
        ids.finding_id[number] = store.addFinding(f);
    }

    for (const auto& e : listField(root, "audit_log")) store.logEdit(auditFromJson(e, ids));
    if (progress) progress(static_cast<int>(frames.size()) + 1, static_cast<int>(frames.size()) + 1);
}

// The document's identification and its inspection record.
InspectionInfo header(const Json& root) {
    if (textField(root, "schema") != kJsonSchemaName) fail("\"schema\" is not \"sitewalk.inspection\"");
    const int version = intField(root, "schema_version", "the file");
    if (version > kJsonSchemaVersion)
        throw ImportError("This export was written by a newer SiteWalk (schema version " + std::to_string(version) +
                          "). Update SiteWalk to import it.");
    if (version < 1) fail("it has no schema version");
    if (!has(root, "inspection")) fail("it has no \"inspection\"");
    return inspectionFromJson(root["inspection"]);
}

// Runs `read`, turning what a record mapping found wrong into an ImportError.
template <class F>
auto readable(F&& read) {
    try {
        return read();
    } catch (const JsonRecordError& e) {
        fail(e.what());
    }
}

}  // namespace

std::unique_ptr<InspectionStore> importJson(const std::string& json_text, const std::filesystem::path& dir,
                                            const ProgressFn& progress) {
    // Refused before parsing: the parser itself copes, but copying or dumping such a document
    // (the settings are kept as text) would overflow the stack.
    if (nestsDeeperThan(json_text, kMaxJsonDepth))
        fail("it nests lists or objects more than " + std::to_string(kMaxJsonDepth) +
             " levels deep, and a SiteWalk export nests fewer than 10");
    const Json root = Json::parse(json_text, nullptr, false);
    if (root.is_discarded() || !root.is_object()) fail("it is not valid JSON");
    const InspectionInfo info = readable([&] { return header(root); });

    // All or nothing: the inspection is built in a folder beside `dir` and renamed to it when
    // complete. Built in place, a killed import left a valid-looking inspection with part of
    // the file (or none of it) that a new import would not replace.
    namespace fs = std::filesystem;
    using K = StoreError::Kind;
    std::error_code ec;
    fs::path target = fs::absolute(dir, ec).lexically_normal();
    if (target.filename().empty()) target = target.parent_path();  // "out/" is "out"
    const fs::path parent = target.parent_path();
    const fs::path staging = parent / ("." + target.filename().string() + ".importing");
    const bool existed = fs::exists(target, ec);
    if (existed && !fs::is_directory(target, ec))
        throw StoreError(K::Invalid, dir.string() + " is a file, not a folder. Choose a new folder for the inspection.");
    if (existed && !fs::is_empty(target, ec))
        throw StoreError(K::Invalid, dir.string() + " is not empty. Choose a new or empty folder: "
                                                    "SiteWalk never writes into a folder that holds other files.");
    fs::create_directories(parent, ec);
    if (::access(parent.c_str(), W_OK) != 0)
        throw StoreError(K::ReadOnly, "Cannot import into " + dir.string() + ": the inspection is built beside it, in " +
                                          parent.string() + ", and renamed when complete, but that folder cannot be "
                                          "written to. Choose a folder inside one you can write to.");
    if (existed) {
        struct stat in{}, beside{};
        if (::stat(target.c_str(), &in) == 0 && ::stat(parent.c_str(), &beside) == 0 && in.st_dev != beside.st_dev)
            throw StoreError(K::Invalid, dir.string() + " is the top of a drive. Import into a new folder on it "
                                                        "(for example " + (target / "inspection").string() + ").");
    }
    // What a killed import left: the name is SiteWalk's own, so it is removed.
    fs::remove_all(staging, ec);

    std::unique_ptr<InspectionStore> store;
    try {
        store = InspectionStore::create(staging, info);
        store->transaction([&] {
            readable([&] { restore(*store, root, progress); });
        });
        store.reset();  // closed: everything is in inspection.sqlite, no WAL to carry along
        fs::rename(staging, target, ec);  // over an empty folder too
        if (ec)
            throw StoreError(K::Io, "Could not rename the imported inspection " + staging.string() + " to " +
                                        target.string() + ": " + ec.message());
    } catch (...) {
        store.reset();
        fs::remove_all(staging, ec);
        throw;
    }
    return InspectionStore::open(target);
}

}  // namespace sitewalk::core::review
