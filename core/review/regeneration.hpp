#pragma once
// Regenerating the B4 report after a review must not undo the inspector's work.
// The rule:
//  - A finding is the inspector's when it is locked, was made by hand (origin human) or
//    has a status other than "open" (confirmed, false alarm, resolved). These are kept
//    exactly as they are and move to the new report.
//  - The other findings (the model's, untouched) are replaced by the new report's.
//  - A new model finding that repeats one of the inspector's (same category and most of
//    its frames shared, or the same title when neither has frames) is suppressed: the
//    inspector has already decided about it — a false alarm stays dismissed.
// planRegeneration is a pure function; applying the plan is one transaction.
#include <string>
#include <vector>

#include "core/store/inspection_store.hpp"

namespace sitewalk::core::review {

struct RegenerationRule {
    double min_frame_overlap = 0.5;  // |shared| / min(|a|, |b|) to call two findings the same
    bool same_category = true;
};

struct RegenerationPlan {
    std::vector<Id> keep;                // the inspector's findings, kept as they are
    std::vector<Id> remove;              // untouched model findings the new report replaces
    std::vector<FindingRecord> add;      // new model findings to add
    struct Suppressed {
        std::size_t proposed = 0;        // index into the proposed findings
        Id duplicate_of = 0;             // the inspector's finding it repeats
    };
    std::vector<Suppressed> suppressed;
};

bool isInspectorsFinding(const FindingRecord& f);
bool sameFinding(const FindingRecord& a, const FindingRecord& b, const RegenerationRule& rule);

RegenerationPlan planRegeneration(const std::vector<FindingRecord>& current,
                                  const std::vector<FindingRecord>& proposed,
                                  const RegenerationRule& rule = {});

// Applies the plan to the store for report `report_id` (kept and added findings point
// at it) and logs the regeneration; for the B4 stage when no review session is open.
void applyRegeneration(InspectionStore& store, Id report_id, const RegenerationPlan& plan,
                       const std::string& who);

}  // namespace sitewalk::core::review
