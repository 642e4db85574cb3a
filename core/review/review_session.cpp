#include "core/review/review_session.hpp"

#include <algorithm>
#include <set>
#include <tuple>

namespace sitewalk::core::review {
namespace {

std::string titled(const std::string& title) {
    return "'" + (title.size() > 40 ? title.substr(0, 37) + "..." : title) + "'";
}

void checkFinding(const FindingRecord& f) {
    if (f.severity < 0 || f.severity > 5) throw ReviewError("Severity goes from 1 (minor) to 5 (critical).");
    if (f.title.empty()) throw ReviewError("A finding needs a title.");
}

// True when the two records differ at most in `locked`.
bool sameFields(const FindingRecord& a, const FindingRecord& b) {
    auto links = [](const FindingRecord& f) {
        auto frames = f.frame_ids;
        auto clauses = f.clause_ids;
        std::sort(frames.begin(), frames.end());
        std::sort(clauses.begin(), clauses.end());
        return std::make_pair(frames, clauses);
    };
    return std::tie(a.report_id, a.status, a.title, a.text, a.severity, a.category, a.corrective_action,
                    a.responsible, a.due_date, a.notes, a.origin, a.flags) ==
               std::tie(b.report_id, b.status, b.title, b.text, b.severity, b.category, b.corrective_action,
                        b.responsible, b.due_date, b.notes, b.origin, b.flags) &&
           links(a) == links(b);
}

}  // namespace

ReviewSession::ReviewSession(InspectionStore& store, std::string who) : store_(store), who_(std::move(who)) {
    if (who_.empty()) who_ = "inspector";
    if (store_.readOnly()) throw ReviewError("This inspection is open read-only; open it for writing to review it.");
}

void ReviewSession::checkLinks(const FindingRecord& f) const {
    for (Id frame : f.frame_ids)
        if (!store_.frame(frame)) throw ReviewError("Frame " + std::to_string(frame) + " is not in this inspection.");
    for (const auto& c : f.clause_ids)
        if (!store_.clause(c))
            throw ReviewError("Clause " + c + " is not among this inspection's regulations; cite one the rules used.");
}

FindingRecord ReviewSession::existing(Id id) const {
    auto f = store_.finding(id);
    if (!f) throw ReviewError("Finding " + std::to_string(id) + " no longer exists; reload the list.");
    return *f;
}

void ReviewSession::push(CommandPtr cmd) {
    auto ctx = context();
    store_.transaction([&] { cmd->apply(ctx); });
    undo_.push_back(std::move(cmd));
    redo_.clear();
}

void ReviewSession::undo() {
    if (undo_.empty()) return;
    auto ctx = context();
    store_.transaction([&] { undo_.back()->revert(ctx); });
    redo_.push_back(std::move(undo_.back()));
    undo_.pop_back();
}

void ReviewSession::redo() {
    if (redo_.empty()) return;
    auto ctx = context();
    store_.transaction([&] { redo_.back()->apply(ctx); });
    undo_.push_back(std::move(redo_.back()));
    redo_.pop_back();
}

void ReviewSession::editFinding(const FindingRecord& updated) {
    const auto before = existing(updated.id);
    FindingRecord after = updated;
    checkFinding(after);
    checkLinks(after);
    if (sameFields(before, after)) {
        if (before.locked == after.locked) return;  // nothing changed
    } else {
        after.locked = true;  // the inspector's version is kept on regeneration
    }
    push(makeUpdateFinding(handles_.handleFor(before.id), before, after, "Edit finding " + titled(after.title)));
}

void ReviewSession::setStatus(Id id, FindingStatus status) {
    auto f = existing(id);
    f.status = status;
    editFinding(f);
}

Id ReviewSession::addFinding(FindingRecord draft) {
    draft.id = 0;
    draft.origin = FindingOrigin::Human;
    draft.locked = true;
    checkFinding(draft);
    checkLinks(draft);
    const Handle h = handles_.fresh();
    push(makeCreateFinding(h, draft, "Add finding " + titled(draft.title)));
    return handles_.row(h);
}

Id ReviewSession::addFindingFromFrame(Id frame_id, const std::string& title) {
    const auto trace = store_.traceFrame(frame_id);  // throws for an unknown frame
    FindingRecord f;
    f.title = title.empty() ? "Hazard seen in frame " + std::to_string(trace.frame.index) : title;
    f.frame_ids = {frame_id};
    f.category = "other";
    if (trace.assessment) {
        f.severity = trace.assessment->severity;
        f.text = trace.assessment->reason;
        if (trace.assessment->cited_rule_id && trace.rules)
            for (const auto& r : trace.rules->rules)
                if (r.id == *trace.assessment->cited_rule_id) f.clause_ids = r.clause_ids;
    }
    if (f.severity < 1) f.severity = 3;
    return addFinding(f);
}

void ReviewSession::deleteFinding(Id id) {
    const auto f = existing(id);
    push(makeDeleteFinding(handles_.handleFor(id), f, "Delete finding " + titled(f.title)));
}

Id ReviewSession::merge(const std::vector<Id>& ids) {
    std::vector<Id> unique;
    for (Id id : ids)
        if (std::find(unique.begin(), unique.end(), id) == unique.end()) unique.push_back(id);
    if (unique.size() < 2) throw ReviewError("Choose two or more findings to merge.");
    const auto target = existing(unique.front());
    FindingRecord merged = target;
    std::vector<CommandPtr> parts;
    std::vector<FindingRecord> others;
    for (std::size_t i = 1; i < unique.size(); ++i) others.push_back(existing(unique[i]));
    for (const auto& o : others) {
        for (Id fr : o.frame_ids)
            if (std::find(merged.frame_ids.begin(), merged.frame_ids.end(), fr) == merged.frame_ids.end())
                merged.frame_ids.push_back(fr);
        for (const auto& c : o.clause_ids)
            if (std::find(merged.clause_ids.begin(), merged.clause_ids.end(), c) == merged.clause_ids.end())
                merged.clause_ids.push_back(c);
        merged.severity = std::max(merged.severity, o.severity);
        if (!o.text.empty() && merged.text.find(o.text) == std::string::npos)
            merged.text += (merged.text.empty() ? "" : "\n\n") + o.text;
        if (merged.corrective_action.empty()) merged.corrective_action = o.corrective_action;
        if (merged.responsible.empty()) merged.responsible = o.responsible;
        if (!o.notes.empty() && merged.notes.find(o.notes) == std::string::npos)
            merged.notes += (merged.notes.empty() ? "" : "\n\n") + o.notes;
        if (merged.due_date.empty() || (!o.due_date.empty() && o.due_date < merged.due_date))
            merged.due_date = o.due_date;
    }
    merged.locked = true;
    parts.push_back(makeUpdateFinding(handles_.handleFor(target.id), target, merged, "merge"));
    for (const auto& o : others) parts.push_back(makeDeleteFinding(handles_.handleFor(o.id), o, "merge"));
    const Handle h = handles_.handleFor(target.id);
    push(makeComposite(std::move(parts), "Merge " + std::to_string(unique.size()) + " findings into " + titled(target.title)));
    return handles_.row(h);
}

std::vector<Id> ReviewSession::split(Id id, const std::vector<std::vector<Id>>& groups) {
    const auto original = existing(id);
    if (groups.size() < 2) throw ReviewError("Split a finding into two or more groups of frames.");
    std::multiset<Id> given;
    for (const auto& g : groups) {
        if (g.empty()) throw ReviewError("Each part of a split needs at least one frame.");
        given.insert(g.begin(), g.end());
    }
    const std::multiset<Id> own(original.frame_ids.begin(), original.frame_ids.end());
    if (given != own) throw ReviewError("Put every frame of the finding in exactly one part of the split.");

    std::vector<CommandPtr> parts;
    FindingRecord first = original;
    first.frame_ids = groups[0];
    first.locked = true;
    const Handle h0 = handles_.handleFor(id);
    parts.push_back(makeUpdateFinding(h0, original, first, "split"));
    std::vector<Handle> made{h0};
    for (std::size_t i = 1; i < groups.size(); ++i) {
        FindingRecord part = original;
        part.id = 0;
        part.frame_ids = groups[i];
        part.title = original.title + " (" + std::to_string(i + 1) + ")";
        part.locked = true;
        const Handle h = handles_.fresh();
        made.push_back(h);
        parts.push_back(makeCreateFinding(h, part, "split"));
    }
    push(makeComposite(std::move(parts), "Split finding " + titled(original.title)));
    std::vector<Id> ids;
    for (Handle h : made) ids.push_back(handles_.row(h));
    return ids;
}

void ReviewSession::overrideVerdict(Id frame_id, SafetyLabel label, const std::string& reason) {
    if (!store_.frame(frame_id)) throw ReviewError("Frame " + std::to_string(frame_id) + " is not in this inspection.");
    const auto before = store_.override_(frame_id);
    if (before && before->label == label && before->reason == reason) return;
    FrameOverride after{frame_id, label, reason, who_, wallNow()};
    push(makeSetOverride(frame_id, before, after, std::string("Mark frame as ") + toString(label)));
}

void ReviewSession::clearOverride(Id frame_id) {
    const auto before = store_.override_(frame_id);
    if (!before) return;
    push(makeSetOverride(frame_id, before, std::nullopt, "Clear the override of a frame"));
}

RegenerationPlan ReviewSession::regenerate(Id report_id, const std::vector<FindingRecord>& proposed,
                                           const RegenerationRule& rule) {
    const auto current = store_.findings();
    auto plan = planRegeneration(current, proposed, rule);
    std::vector<CommandPtr> parts;
    for (Id id : plan.remove) parts.push_back(makeDeleteFinding(handles_.handleFor(id), existing(id), "regenerate"));
    for (Id id : plan.keep) {
        const auto f = existing(id);
        if (f.report_id == report_id) continue;
        auto moved = f;
        moved.report_id = report_id;
        parts.push_back(makeUpdateFinding(handles_.handleFor(id), f, moved, "regenerate"));
    }
    for (auto f : plan.add) {
        f.report_id = report_id;
        parts.push_back(makeCreateFinding(handles_.fresh(), f, "regenerate"));
    }
    push(makeComposite(std::move(parts), "Regenerate the report"));
    return plan;
}

}  // namespace sitewalk::core::review
