#pragma once
// Helpers of the inspection store's tests (inspection_store_test, inspection_store_upgrade_test):
// reading a table's columns straight from SQLite, and writing one frame's whole chain of
// artifacts, caption to finding.
#include <sqlite3.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/store/inspection_store.hpp"
#include "tests/core/store/test_util.hpp"

namespace sitewalk::core::test {

// The column names of `table`, in order.
inline std::vector<std::string> columnsOf(sqlite3* db, const std::string& table) {
    std::vector<std::string> out;
    sqlite3_stmt* st = nullptr;
    sqlite3_prepare_v2(db, ("PRAGMA table_info(" + table + ")").c_str(), -1, &st, nullptr);
    while (sqlite3_step(st) == SQLITE_ROW) out.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(st, 1)));
    sqlite3_finalize(st);
    return out;
}

inline bool hasColumn(sqlite3* db, const std::string& table, const std::string& column) {
    const auto cols = columnsOf(db, table);
    return std::find(cols.begin(), cols.end(), column) != cols.end();
}

struct Pipeline {
    Id frame, caption, retrieval, rules, assessment, finding;
};

// One frame through all four stages, as the AI pipeline writes it.
inline Pipeline writeFullChain(InspectionStore& s, double t) {
    Pipeline p{};
    p.frame = s.addFrame(test::sampleFrame(t), test::fakeJpeg(100));
    s.setFrameTruth({p.frame, std::nullopt, SafetyLabel::Unsafe, {"A1", "A4"}});
    s.upsertClause({"1926.1053(b)(1)", "1926.1053", "Ladders.", "Ladders shall extend at least 3 feet ..."});
    s.upsertClause({"1926.25(a)", "1926.25", "Housekeeping.", "Form and scrap lumber ... shall be kept cleared"});
    ModelCallRecord call;
    call.frame_id = p.frame;
    call.stage = ModelStage::Caption;
    call.model = "gemma3:12b";
    call.template_id = "caption";
    call.template_version = 1;
    call.prompt_hash = "abc";
    call.started_at = wallNow();
    call.raw_reply = "{\"caption\": \"a ladder\"}";
    const Id c1 = s.addModelCall(call);
    p.caption = s.addCaption({0, p.frame, "A ladder leans on a machine next to bricks.", c1});
    p.retrieval = s.addRetrieval({0, p.frame, p.caption, "ladder machine bricks", RetrievalMode::Bm25,
                                  {{"1926.1053(b)(1)", 7.5}, {"1926.25(a)", 3.25}}});
    call.stage = ModelStage::Rules;
    const Id c2 = s.addModelCall(call);
    RuleSetRecord rs{0, p.frame, p.caption, p.retrieval, c2, {}};
    rs.rules.push_back({0, SafetyLabel::Unsafe, 1, "Ladders need stable support", "ladder rests on a machine", {"1926.1053(b)(1)"}, ""});
    rs.rules.push_back({0, SafetyLabel::Safe, 1, "Walkways are clear", "no material in the aisle", {"1926.25(a)"}, ""});
    p.rules = s.addRuleSet(rs);
    const auto stored = s.latestRuleSet(p.frame);
    call.stage = ModelStage::Assessment;
    const Id c3 = s.addModelCall(call);
    p.assessment = s.addAssessment({0, p.frame, p.rules, AssessmentStatus::Ok, 5, SafetyLabel::Unsafe,
                                    "The ladder is not secured.", stored->rules.front().id, c3, HazardCategory::StruckBy});
    FindingRecord fi;
    fi.title = "Unsecured ladder";
    fi.severity = 5;
    fi.category = "falls";
    fi.frame_ids = {p.frame};
    fi.clause_ids = {"1926.1053(b)(1)"};
    p.finding = s.addFinding(fi);
    return p;
}

}  // namespace sitewalk::core::test
