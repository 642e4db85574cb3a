#pragma once
// The edits of a review as undoable commands over the store (command pattern). Every
// apply/revert writes to the database at once and logs to the audit log.
// Findings are named by handles, not row ids: undoing a delete re-creates the row
// under a new id, and the handle follows it.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/store/inspection_store.hpp"

namespace sitewalk::core::review {

using Handle = std::int64_t;

// Handle <-> current row id. Owned by the session; one thread.
class HandleTable {
public:
    Handle handleFor(Id row);              // the handle of a live row (made on first use)
    Id row(Handle h) const;                // 0 when the finding does not exist now
    void bind(Handle h, Id row);           // the finding was (re)created as `row`
    void unbind(Handle h);                 // the finding was deleted
    Handle fresh();                        // a handle for a finding about to be created

private:
    std::map<Handle, Id> rows_;
    std::map<Id, Handle> handles_;
    Handle next_ = 1;
};

struct CommandContext {
    InspectionStore& store;
    HandleTable& handles;
    std::string who;
};

class ReviewCommand {
public:
    virtual ~ReviewCommand() = default;
    virtual void apply(CommandContext& c) = 0;
    virtual void revert(CommandContext& c) = 0;
    virtual std::string text() const = 0;  // "Edit finding 'Open edge'" for the undo menu
};

using CommandPtr = std::unique_ptr<ReviewCommand>;

// Every field of a finding from `before` to `after` (ids ignored: the handle decides).
CommandPtr makeUpdateFinding(Handle h, FindingRecord before, FindingRecord after, std::string text);
// A new finding (apply adds it, revert deletes it).
CommandPtr makeCreateFinding(Handle h, FindingRecord record, std::string text);
// Deletes a finding (revert re-creates it with all its fields).
CommandPtr makeDeleteFinding(Handle h, FindingRecord record, std::string text);
// A frame's verdict override from `before` to `after` (nullopt = no override).
CommandPtr makeSetOverride(Id frame_id, std::optional<FrameOverride> before, std::optional<FrameOverride> after,
                           std::string text);
// Several commands as one step, applied in order and reverted in reverse, atomically.
CommandPtr makeComposite(std::vector<CommandPtr> parts, std::string text);

}  // namespace sitewalk::core::review
