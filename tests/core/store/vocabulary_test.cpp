// The records' closed vocabularies: each value has one spelling, comes back from the store
// as it went in, and a spelling SiteWalk never writes is refused as a corrupt database,
// naming the word.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <functional>
#include <set>

#include "core/store/inspection_store.hpp"
#include "tests/core/store/test_util.hpp"

using namespace sitewalk::core;
using sitewalk::core::test::TempDir;

namespace {

template <class E>
class VocabularyTest : public ::testing::Test {};

using Vocabularies = ::testing::Types<SafetyLabel, SourceKind, RetrievalMode, AssessmentStatus, FindingStatus,
                                      FindingOrigin, HazardCategory, ReportFormat, AuditEntity, MapFileKind, ModelStage,
                                      PlacementKind, WebhookEvent, DeliveryState>;
TYPED_TEST_SUITE(VocabularyTest, Vocabularies);

TYPED_TEST(VocabularyTest, every_value_has_one_spelling_that_reads_back_exactly) {
    std::set<std::string> words;
    for (const TypeParam v : allValues<TypeParam>()) {
        const std::string word = toString(v);
        EXPECT_NE(word, "?");
        EXPECT_TRUE(words.insert(word).second) << "two values spelled " << word;
        EXPECT_EQ(fromString<TypeParam>(word), v) << word;
        std::string upper = word;
        for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        if (upper != word) {
            EXPECT_FALSE(fromString<TypeParam>(upper)) << "the spelling is exact: " << upper;
        }
        EXPECT_FALSE(fromString<TypeParam>(" " + word)) << "no trimming";
        EXPECT_NE(spellings<TypeParam>().find("\"" + word + "\""), std::string::npos);
    }
    EXPECT_FALSE(fromString<TypeParam>(""));
    EXPECT_FALSE(fromString<TypeParam>("unknown-word"));
    EXPECT_STREQ(toString(std::optional<TypeParam>{}), "");
}

TEST(Vocabulary, the_words_are_the_ones_sql_and_the_export_have_always_used) {
    EXPECT_EQ(spellings<FindingStatus>(), R"("open", "confirmed", "false_alarm" or "resolved")");
    EXPECT_EQ(spellings<HazardCategory>(), R"("falls", "housekeeping", "ppe", "electrical", "struck_by" or "other")");
    EXPECT_EQ(spellings<ModelStage>(), R"("B1", "B2", "B3", "B4" or "embed")");
    EXPECT_EQ(spellings<MapFileKind>(), R"("points_pcd", "octomap_bt", "pose_graph_json" or "grid_pgm")");
    EXPECT_EQ(spellings<SafetyLabel>(), R"("safe" or "unsafe")");
    EXPECT_EQ(spellings<WebhookEvent>(), R"("report.ready" or "finding.status_changed")");
    EXPECT_EQ(spellings<DeliveryState>(), R"("held", "pending", "delivered" or "failed")");
}

// A store with one record of each kind that carries a vocabulary word.
struct Records {
    std::unique_ptr<InspectionStore> store;
    Id frame = 0, rule_set = 0, finding = 0;
};

Records writeOneOfEach(const std::filesystem::path& dir) {
    Records r;
    r.store = InspectionStore::create(dir, test::sampleInfo());
    auto& s = *r.store;
    r.frame = s.addFrame(test::sampleFrame(1.0), test::fakeJpeg(10));
    ModelCallRecord call;
    call.frame_id = r.frame;
    call.model = "m";
    s.addModelCall(call);
    s.addRetrieval({0, r.frame, std::nullopt, "q", RetrievalMode::Bm25, {}});
    r.rule_set = s.addRuleSet({0, r.frame, std::nullopt, std::nullopt, std::nullopt,
                               {{0, SafetyLabel::Unsafe, 1, "p", "c", {}, ""}}});
    s.addAssessment({0, r.frame, std::nullopt, AssessmentStatus::Ok, 4, SafetyLabel::Unsafe, "r", std::nullopt,
                     std::nullopt, HazardCategory::Falls});
    s.setOverride({r.frame, SafetyLabel::Safe, "fine", "ana", {}});
    s.addReport({0, ReportFormat::Formal, "text", std::nullopt, {}});
    FindingRecord f;
    f.title = "t";
    f.frame_ids = {r.frame};
    r.finding = s.addFinding(f);
    s.addMapFile({0, MapFileKind::PointsPcd, "maps/map.pcd", {}});
    return r;
}

TEST(StoreVocabulary, every_value_round_trips_through_the_store) {
    TempDir tmp;
    auto r = writeOneOfEach(tmp.path() / "i");
    auto& s = *r.store;
    for (const auto stage : allValues<ModelStage>()) {
        ModelCallRecord c;
        c.stage = stage;
        EXPECT_EQ(s.modelCall(s.addModelCall(c))->stage, stage);
    }
    for (const auto mode : allValues<RetrievalMode>()) {
        s.addRetrieval({0, r.frame, std::nullopt, "q", mode, {}});
        EXPECT_EQ(s.latestRetrieval(r.frame)->mode, mode);
    }
    for (const auto kind : allValues<SafetyLabel>()) {
        s.addRuleSet({0, r.frame, std::nullopt, std::nullopt, std::nullopt, {{0, kind, 1, "p", "c", {}, ""}}});
        EXPECT_EQ(s.latestRuleSet(r.frame)->rules.at(0).kind, kind);
        s.setOverride({r.frame, kind, "", "ana", {}});
        EXPECT_EQ(s.override_(r.frame)->label, kind);
    }
    for (const auto status : allValues<AssessmentStatus>()) {
        for (const auto category : allValues<HazardCategory>()) {
            const bool failed = status == AssessmentStatus::Failed;
            AssessmentRecord a{0, r.frame, std::nullopt, status, failed ? 0 : 3,
                               failed ? std::nullopt : std::optional(SafetyLabel::Unsafe), "", std::nullopt,
                               std::nullopt, category};
            s.addAssessment(a);
            const auto back = s.latestAssessment(r.frame);
            EXPECT_EQ(back->status, status);
            EXPECT_EQ(back->label, a.label);
            EXPECT_EQ(back->category, category);
        }
    }
    AssessmentRecord old_style{0, r.frame, std::nullopt, AssessmentStatus::Failed, 0, std::nullopt, "", std::nullopt,
                               std::nullopt, std::nullopt};
    s.addAssessment(old_style);
    EXPECT_FALSE(s.latestAssessment(r.frame)->category) << "none is stored as '' and read back as none";
    EXPECT_FALSE(s.latestAssessment(r.frame)->label);
    for (const auto format : allValues<ReportFormat>()) {
        s.addReport({0, format, "", std::nullopt, {}});
        EXPECT_EQ(s.latestReport()->format, format);
    }
    for (const auto status : allValues<FindingStatus>()) {
        for (const auto origin : allValues<FindingOrigin>()) {
            auto f = *s.finding(r.finding);
            f.status = status;
            f.origin = origin;
            s.updateFinding(f, "ana");
            EXPECT_EQ(s.finding(r.finding)->status, status);
            EXPECT_EQ(s.finding(r.finding)->origin, origin);
        }
    }
    for (const auto entity : allValues<AuditEntity>()) {
        s.logEdit({0, entity, 1, "field", "a", "b", "ana", {}});
        EXPECT_EQ(s.auditLog().back().entity, entity);
    }
    for (const auto kind : allValues<MapFileKind>()) {
        s.addMapFile({0, kind, "maps/x", {}});
        EXPECT_EQ(s.mapFiles().back().kind, kind);
    }
    // The words in SQL are the vocabulary's, so older SiteWalks read the same rows.
    sqlite3_stmt* q = nullptr;
    ASSERT_EQ(sqlite3_prepare_v2(s.handle(), "SELECT status, origin FROM findings", -1, &q, nullptr), SQLITE_OK);
    ASSERT_EQ(sqlite3_step(q), SQLITE_ROW);
    EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(q, 0)), "resolved");
    EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(q, 1)), "human");
    sqlite3_finalize(q);
}

// A word written into the database by something else than SiteWalk (the CHECK constraints
// that guard some columns switched off, as a hand edit could) is refused when read.
TEST(StoreVocabulary, an_unknown_word_in_any_column_is_refused_as_corrupt_and_named) {
    struct Column {
        const char* update;
        const char* word;
        std::function<void(const InspectionStore&, const Records&)> read;
    };
    const std::vector<Column> columns{
        {"UPDATE inspection SET source_kind = 'drone'", "drone", [](auto& s, auto&) { s.info(); }},
        {"UPDATE model_calls SET stage = 'B9'", "B9", [](auto& s, auto&) { s.modelCalls(); }},
        {"UPDATE retrievals SET mode = 'dense'", "dense", [](auto& s, auto& r) { s.latestRetrieval(r.frame); }},
        {"UPDATE rules SET kind = 'risky'", "risky", [](auto& s, auto& r) { s.latestRuleSet(r.frame); }},
        {"UPDATE assessments SET status = 'maybe'", "maybe", [](auto& s, auto& r) { s.latestAssessment(r.frame); }},
        {"UPDATE assessments SET label = 'risky'", "risky", [](auto& s, auto&) { s.latestAssessments(); }},
        {"UPDATE assessments SET category = 'fire'", "fire", [](auto& s, auto& r) { s.latestAssessment(r.frame); }},
        {"UPDATE frame_overrides SET label = 'fine'", "fine", [](auto& s, auto& r) { s.override_(r.frame); }},
        {"UPDATE reports SET format = 'poem'", "poem", [](auto& s, auto&) { s.latestReport(); }},
        {"UPDATE findings SET status = 'pending'", "pending", [](auto& s, auto& r) { s.finding(r.finding); }},
        {"UPDATE findings SET origin = 'robot'", "robot", [](auto& s, auto&) { s.findings(); }},
        {"UPDATE audit_log SET entity = 'clause'", "clause", [](auto& s, auto&) { s.auditLog(); }},
        {"UPDATE map_files SET kind = 'mesh_obj'", "mesh_obj", [](auto& s, auto&) { s.mapFiles(); }},
        {"UPDATE frame_truth SET label = 'risky'", "risky", [](auto& s, auto&) { s.frameTruths(); }},
    };
    int n = 0;
    for (const auto& c : columns) {
        TempDir tmp;
        const auto dir = tmp.path() / ("i" + std::to_string(n++));
        auto r = writeOneOfEach(dir);
        r.store->logEdit({0, AuditEntity::Frame, r.frame, "f", "", "", "ana", {}});
        r.store->setFrameTruth({r.frame, std::nullopt, SafetyLabel::Safe, {}});
        ASSERT_NO_THROW(c.read(*r.store, r)) << c.update;
        sqlite3* db = r.store->handle();
        ASSERT_EQ(sqlite3_exec(db, "PRAGMA ignore_check_constraints = ON", nullptr, nullptr, nullptr), SQLITE_OK);
        ASSERT_EQ(sqlite3_exec(db, c.update, nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
        try {
            c.read(*r.store, r);
            ADD_FAILURE() << "read an unknown word after " << c.update;
        } catch (const StoreError& e) {
            EXPECT_EQ(e.kind(), StoreError::Kind::Corrupt) << c.update;
            const std::string m = e.what();
            EXPECT_NE(m.find(std::string("'") + c.word + "'"), std::string::npos) << m;
            EXPECT_NE(m.find(dir.string()), std::string::npos) << "names the inspection: " << m;
            EXPECT_NE(m.find("changed outside SiteWalk"), std::string::npos) << m;
        }
    }
}

}  // namespace
