#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "core/review/exporter.hpp"
#include "core/review/json_export.hpp"
#include "core/review/json_import.hpp"
#include "core/review/report_exporters.hpp"
#include "core/review/review_session.hpp"
#include "review_fixture.hpp"

using namespace sitewalk::core;
using namespace sitewalk::core::review;
using namespace sitewalk::core::review::test;

namespace {

std::string exportOf(const InspectionStore& store) { return exportJson(loadSnapshot(store)); }

// The sample after a review: edits, a deletion, a merge, overrides, a hand-made finding.
void reviewSample(Sample& s) {
    ReviewSession r(*s.store, "ana");
    auto f = *r.finding(s.findings[0]);
    f.title = "Ladder (reviewed) \"quoted\" \xC3\xA9";
    f.corrective_action = "Use a longer ladder; secure it.";
    f.responsible = "Foreman";
    f.due_date = "2026-12-20";
    f.notes = "Told the foreman at 10:40;\nhe will re-tie it today.";
    r.editFinding(f);
    r.setStatus(s.findings[2], FindingStatus::FalseAlarm);
    r.overrideVerdict(s.frames[1], SafetyLabel::Safe, "a container");
    r.overrideVerdict(s.frames[1], SafetyLabel::Unsafe, "no, a ladder");
    r.overrideVerdict(s.frames[4], SafetyLabel::Unsafe, "open edge");
    r.addFindingFromFrame(s.frames[4], "Open edge without guardrail");
    r.merge({s.findings[0], s.findings[1]});
}

}  // namespace

TEST(JsonRoundTrip, export_import_export_gives_identical_bytes) {
    TempDir a("rt-a"), b("rt-b"), c("rt-c");
    auto s = makeSample(a.path(), " Caption with <script>alert(1)</script> and \"quotes\".");
    reviewSample(s);
    const std::string first = exportOf(*s.store);

    auto imported = importJson(first, b.path());
    EXPECT_EQ(imported->integrityCheck(), "ok");
    const std::string second = exportOf(*imported);
    EXPECT_EQ(first.size(), second.size());
    EXPECT_TRUE(first == second) << "the second export differs from the first";

    // And once more, from the copy of the copy.
    auto again = importJson(second, c.path());
    EXPECT_TRUE(exportOf(*again) == first);
}

TEST(JsonRoundTrip, the_export_holds_the_whole_trace) {
    TempDir a("rt-trace");
    auto s = makeSample(a.path());
    reviewSample(s);
    const auto j = nlohmann::json::parse(exportOf(*s.store));
    EXPECT_EQ(j["schema"], "sitewalk.inspection");
    EXPECT_EQ(j["schema_version"], 2);
    EXPECT_EQ(j["inspection"]["inspector"], "Ana Ruiz");
    EXPECT_EQ(j["inspection"]["settings"]["b1_model"], "gemma3:12b");
    ASSERT_EQ(j["frames"].size(), 6u);
    const auto& f1 = j["frames"][1];
    EXPECT_EQ(f1["index"], 1);
    EXPECT_TRUE(f1["image"]["base64"].is_string());
    EXPECT_EQ(f1["caption"]["text"].get<std::string>().rfind("Frame 1:", 0), 0u);
    EXPECT_EQ(f1["retrieval"]["clauses"][0]["clause_id"], "1926.1053(b)(1)");
    EXPECT_EQ(f1["rules"]["rules"].size(), 2u);
    EXPECT_EQ(f1["assessment"]["cited_rule"], 0);
    EXPECT_EQ(f1["assessment"]["label"], "unsafe");
    EXPECT_EQ(f1["override"]["label"], "unsafe");
    EXPECT_EQ(f1["labels"]["assessment"], "B1-3AB");
    EXPECT_TRUE(f1["assessment"]["model_call"].is_number());
    EXPECT_EQ(j["clauses"].size(), 3u);
    ASSERT_EQ(j["findings"].size(), 3u);  // merged: 3 + 1 added - 1 merged away
    EXPECT_EQ(j["findings"][0]["frames"], nlohmann::json::array({1, 2, 3}));
    EXPECT_FALSE(j["audit_log"].empty());
    EXPECT_EQ(j["model_calls"].back()["stage"], "B4");
}

// A frame the frame selection left out (a near-duplicate) keeps its skip through export and
// import: without it a re-imported inspection shows the frame as still waiting for analysis.
TEST(JsonRoundTrip, a_skipped_frame_stays_skipped_through_export_and_import) {
    TempDir a("rt-skip-a"), b("rt-skip-b");
    auto s = makeSample(a.path());
    FrameRecord f;
    f.index = 6;
    f.stamp = Timestamp::fromSeconds(25.5);
    f.width = 160;
    f.height = 120;
    f.source = "sim:A";
    const Id skipped = s.store->addFrame(f, makeJpeg(160, 120, 6));
    const std::string reason = "near-duplicate of frame 5 (image 0.99 alike, moved 0.02 m)";
    s.store->markSkipped(skipped, reason, Timestamp{1'766'500'000'123'456'789});

    const std::string first = exportOf(*s.store);
    const auto j = nlohmann::json::parse(first);
    ASSERT_EQ(j["frames"].size(), 7u);
    EXPECT_TRUE(j["frames"][0]["skip"].is_null());
    EXPECT_EQ(j["frames"][6]["skip"]["reason"], reason);
    EXPECT_EQ(j["frames"][6]["skip"]["at_ns"], 1'766'500'000'123'456'789LL);
    EXPECT_TRUE(j["frames"][6]["assessment"].is_null());

    auto imported = importJson(first, b.path());
    const auto frames = imported->frames();
    ASSERT_EQ(frames.size(), 7u);
    const auto back = imported->skip(frames[6].id);
    ASSERT_TRUE(back.has_value()) << "the import lost the skip";
    EXPECT_EQ(back->reason, reason);
    EXPECT_EQ(back->at.ns, 1'766'500'000'123'456'789LL);
    EXPECT_FALSE(imported->skip(frames[5].id).has_value());
    EXPECT_TRUE(exportOf(*imported) == first) << "the second export differs from the first";

    // The reports' frame tables say so too, instead of "-" (not analysed).
    const std::string md = exportMarkdown(loadSnapshot(*imported));
    const auto row = md.find("\n| 6 | ", md.find("## Appendix: frames"));
    ASSERT_NE(row, std::string::npos) << md;
    const std::string line = md.substr(row + 1, md.find('\n', row + 1) - row - 1);
    EXPECT_NE(line.find("| skipped |"), std::string::npos) << line;
}

// The simulator's truth travels apart from the frame records ("frame_truth", keyed by frame
// index) and comes back into the store's truth table, pose included.
TEST(JsonRoundTrip, the_ground_truth_is_written_apart_from_the_frames_and_restored) {
    TempDir a("rt-truth-a"), b("rt-truth-b");
    auto s = makeSample(a.path());
    const std::string first = exportOf(*s.store);
    const auto j = nlohmann::json::parse(first);
    for (const auto& f : j["frames"]) {
        EXPECT_FALSE(f.contains("gt_label")) << "frame " << f["index"];
        EXPECT_FALSE(f.contains("gt_hazards")) << "frame " << f["index"];
        EXPECT_FALSE(f.contains("truth")) << "frame " << f["index"];
    }
    const auto& truth = j["frame_truth"];
    ASSERT_EQ(truth.size(), 5u);  // frame 4 has none
    EXPECT_EQ(truth[0]["frame"], 0);
    EXPECT_EQ(truth[0]["label"], "safe");
    EXPECT_EQ(truth[0]["hazards"], nlohmann::json::array());
    EXPECT_TRUE(truth[0]["pose"].is_object());
    EXPECT_EQ(truth[3]["frame"], 3);
    EXPECT_EQ(truth[3]["label"], "unsafe");
    EXPECT_EQ(truth[3]["hazards"], nlohmann::json::array({"ladder_1"}));
    EXPECT_DOUBLE_EQ(truth[3]["pose"]["x"].get<double>(), 1.5 * 3 + 0.09);
    EXPECT_EQ(truth[4]["frame"], 5);
    EXPECT_TRUE(truth[4]["pose"].is_null());

    auto imported = importJson(first, b.path());
    const auto before = s.store->frameTruths();
    const auto after = imported->frameTruths();
    ASSERT_EQ(after.size(), before.size());
    const auto frames = imported->frames();
    for (std::size_t i = 0; i < after.size(); ++i) {
        const auto frame = imported->frame(after[i].frame_id);
        ASSERT_TRUE(frame.has_value());
        EXPECT_EQ(frame->index, s.store->frame(before[i].frame_id)->index);
        EXPECT_EQ(after[i].label, before[i].label);
        EXPECT_EQ(after[i].hazards, before[i].hazards);
        ASSERT_EQ(after[i].pose.has_value(), before[i].pose.has_value());
        if (before[i].pose) {
            EXPECT_TRUE(after[i].pose->isApprox(*before[i].pose, 1e-6));
        }
    }
    EXPECT_FALSE(imported->frameTruth(frames[4].id).has_value());
    EXPECT_TRUE(exportOf(*imported) == first) << "the second export differs from the first";
}

// Exports of schema version 1 kept the truth in the frame records (gt_label, gt_hazards).
TEST(JsonImport, reads_the_ground_truth_of_a_version_one_export) {
    TempDir a("imp-v1-a"), b("imp-v1-b");
    auto s = makeSample(a.path());
    auto j = nlohmann::json::parse(exportOf(*s.store));
    j["schema_version"] = 1;
    j.erase("frame_truth");
    for (auto& f : j["frames"]) {
        const int i = f["index"].get<int>();
        f["gt_label"] = i == 2 ? nlohmann::json(nullptr) : nlohmann::json(i % 2 ? "unsafe" : "safe");
        f["gt_hazards"] = i % 2 ? nlohmann::json::array({"ladder_1"}) : nlohmann::json::array();
    }
    auto imported = importJson(j.dump(), b.path());
    const auto frames = imported->frames();
    ASSERT_EQ(frames.size(), 6u);
    const auto truths = imported->frameTruths();
    ASSERT_EQ(truths.size(), 5u);  // frame 2 said nothing (no label, no hazards)
    EXPECT_FALSE(imported->frameTruth(frames[2].id).has_value());
    const auto t3 = imported->frameTruth(frames[3].id);
    ASSERT_TRUE(t3.has_value());
    EXPECT_EQ(t3->label, SafetyLabel::Unsafe);
    EXPECT_EQ(t3->hazards, std::vector<std::string>{"ladder_1"});
    EXPECT_FALSE(t3->pose.has_value());
    EXPECT_EQ(imported->frameTruth(frames[4].id)->label, SafetyLabel::Safe);
    // Exported again, it is a version 2 file with the truth apart.
    const auto again = nlohmann::json::parse(exportOf(*imported));
    EXPECT_EQ(again["schema_version"], 2);
    EXPECT_EQ(again["frame_truth"].size(), 5u);
    EXPECT_FALSE(again["frames"][3].contains("gt_label"));
}

TEST(JsonImport, a_malformed_ground_truth_fails_cleanly) {
    TempDir a("imp-truth-src"), b("imp-truth-bad");
    auto s = makeSample(a.path());
    const auto good = nlohmann::json::parse(exportOf(*s.store));
    for (const auto& [key, value] : std::vector<std::pair<std::string, nlohmann::json>>{
             {"label", "dangerous"}, {"hazards", "ladder_1"}, {"pose", {{"x", 1}}}, {"frame", 42}}) {
        auto j = good;
        j["frame_truth"][1][key] = value;
        try {
            importJson(j.dump(), b.path());
            FAIL() << "imported a bad " << key;
        } catch (const ImportError& e) {
            EXPECT_NE(std::string(e.what()).find("not a SiteWalk inspection export we can read"), std::string::npos)
                << e.what();
        }
        EXPECT_FALSE(std::filesystem::exists(b.path())) << key;
    }
}

// Every vocabulary word of the file is read back into its enum: a word SiteWalk does not
// write is refused in words that name the record and the word, and nothing is left behind.
TEST(JsonImport, an_unknown_word_in_any_vocabulary_field_is_refused) {
    TempDir a("imp-word-src"), b("imp-word-bad");
    auto s = makeSample(a.path());
    reviewSample(s);
    const auto good = nlohmann::ordered_json::parse(exportOf(*s.store));
    ASSERT_FALSE(good["frames"][1]["override"].is_null());
    struct Field {
        nlohmann::ordered_json::json_pointer at;
        const char* where;  // how the message names the record
    };
    using Ptr = nlohmann::ordered_json::json_pointer;
    const std::vector<Field> fields{
        {Ptr("/inspection/source_kind"), "the inspection has an unknown source kind"},
        {Ptr("/model_calls/0/stage"), "model call 1 has an unknown model stage"},
        {Ptr("/frames/1/retrieval/mode"), "the retrieval of frame 1 has an unknown retrieval mode"},
        {Ptr("/frames/1/rules/rules/0/kind"), "a rule of the rules of frame 1 has an unknown safety label"},
        {Ptr("/frames/1/assessment/status"), "the assessment of frame 1 has an unknown assessment status"},
        {Ptr("/frames/1/assessment/label"), "the assessment of frame 1 has an unknown safety label"},
        {Ptr("/frames/1/assessment/category"), "the assessment of frame 1 has an unknown hazard category"},
        {Ptr("/frames/1/override/label"), "the override of frame 1 has an unknown safety label"},
        {Ptr("/report/format"), "the report has an unknown report format"},
        {Ptr("/findings/0/status"), "finding 1 has an unknown finding status"},
        {Ptr("/findings/0/origin"), "finding 1 has an unknown finding origin"},
        {Ptr("/audit_log/0/entity"), "an entry of the audit log has an unknown audit subject"},
    };
    for (const auto& f : fields) {
        ASSERT_TRUE(good.contains(f.at)) << f.at.to_string();
        ASSERT_TRUE(good[f.at].is_string()) << f.at.to_string();
        for (const char* word : {"bogus", "Unsafe"}) {
            auto j = good;
            j[f.at] = word;
            try {
                importJson(j.dump(), b.path());
                ADD_FAILURE() << "imported '" << word << "' at " << f.at.to_string();
            } catch (const ImportError& e) {
                const std::string m = e.what();
                EXPECT_NE(m.find("not a SiteWalk inspection export we can read"), std::string::npos) << m;
                EXPECT_NE(m.find(f.where), std::string::npos) << m;
                EXPECT_NE(m.find(std::string("('") + word + "'"), std::string::npos) << m;
                EXPECT_NE(m.find("SiteWalk writes \""), std::string::npos) << "lists the words it knows: " << m;
            }
            EXPECT_FALSE(std::filesystem::exists(b.path())) << f.at.to_string();
        }
    }
    // Where a word may be empty (no verdict, an assessment from before categories), "" is none.
    auto j = good;
    j["frames"][1]["assessment"]["category"] = "";
    auto imported = importJson(j.dump(), b.path());
    EXPECT_FALSE(imported->latestAssessment(imported->frames()[1].id)->category.has_value());
}

// One mapping per record: every value of every vocabulary goes out and comes back, and the
// second export is the first, byte for byte.
TEST(JsonRoundTrip, every_vocabulary_value_survives_export_and_import) {
    TempDir a("rt-vocab-a"), b("rt-vocab-b");
    auto s = makeSample(a.path());
    auto& st = *s.store;
    const auto frames = st.frames();
    std::size_t i = 0;
    for (const auto status : allValues<AssessmentStatus>())
        for (const auto category : allValues<HazardCategory>()) {
            const Id frame = frames[i++ % frames.size()].id;
            const bool failed = status == AssessmentStatus::Failed;
            st.addAssessment({0, frame, std::nullopt, status, failed ? 0 : 4,
                              failed ? std::nullopt : std::optional(SafetyLabel::Unsafe), "r", std::nullopt,
                              std::nullopt, category});
            st.addRetrieval({0, frame, std::nullopt, "q", i % 2 ? RetrievalMode::Hybrid : RetrievalMode::Bm25, {}});
        }
    std::size_t k = 0;
    for (const auto stage : allValues<ModelStage>()) {  // each behind an assessment, so the export holds it
        ModelCallRecord c;
        c.stage = stage;
        c.frame_id = frames[k].id;
        st.addAssessment({0, frames[k].id, std::nullopt, AssessmentStatus::Ok, 2, SafetyLabel::Safe, "r", std::nullopt,
                          st.addModelCall(c), HazardCategory::Other});
        ++k;
    }
    for (const auto status : allValues<FindingStatus>())
        for (const auto origin : allValues<FindingOrigin>()) {
            FindingRecord f;
            f.title = std::string(toString(status)) + " " + toString(origin);
            f.status = status;
            f.origin = origin;
            f.category = "scaffolding";  // the inspector's own word stays as written
            st.addFinding(f);
        }
    for (const auto entity : allValues<AuditEntity>()) st.logEdit({0, entity, 1, "f", "a", "b", "ana", {}});
    for (const auto format : allValues<ReportFormat>()) {
        st.addReport({0, format, "text", std::nullopt, {}});
        const std::string first = exportOf(st);
        const auto j = nlohmann::json::parse(first);
        EXPECT_EQ(j["report"]["format"], toString(format));
        std::filesystem::remove_all(b.path());
        auto imported = importJson(first, b.path());
        EXPECT_EQ(imported->latestReport()->format, format);
        const std::string second = exportOf(*imported);
        EXPECT_TRUE(second == first) << "the second export differs from the first";
    }
    const auto j = nlohmann::json::parse(exportOf(st));
    std::set<std::string> stages, statuses, origins, entities, modes;
    for (const auto& c : j["model_calls"]) stages.insert(c["stage"].get<std::string>());
    for (const auto& f : j["findings"]) {
        statuses.insert(f["status"].get<std::string>());
        origins.insert(f["origin"].get<std::string>());
    }
    for (const auto& e : j["audit_log"]) entities.insert(e["entity"].get<std::string>());
    EXPECT_EQ(stages, (std::set<std::string>{"B1", "B2", "B3", "B4", "embed"}));
    EXPECT_EQ(statuses, (std::set<std::string>{"open", "confirmed", "false_alarm", "resolved"}));
    EXPECT_EQ(origins, (std::set<std::string>{"model", "human"}));
    EXPECT_EQ(entities, (std::set<std::string>{"finding", "frame", "report"}));
}

TEST(JsonImport, refuses_a_newer_schema_and_leaves_nothing_behind) {
    TempDir a("imp-new");
    nlohmann::json j{{"schema", "sitewalk.inspection"}, {"schema_version", 99}, {"inspection", nlohmann::json::object()}};
    try {
        importJson(j.dump(), a.path());
        FAIL() << "imported a file from the future";
    } catch (const ImportError& e) {
        EXPECT_NE(std::string(e.what()).find("newer SiteWalk"), std::string::npos);
    }
    EXPECT_FALSE(std::filesystem::exists(a.path()));
}

TEST(JsonImport, a_broken_reference_fails_cleanly) {
    TempDir a("imp-src"), b("imp-bad");
    auto s = makeSample(a.path());
    auto j = nlohmann::json::parse(exportOf(*s.store));
    j["findings"][0]["frames"] = nlohmann::json::array({42});
    EXPECT_THROW(importJson(j.dump(), b.path()), ImportError);
    EXPECT_FALSE(std::filesystem::exists(b.path()));
    EXPECT_THROW(importJson("not json", b.path()), ImportError);
}

TEST(Exporter, writes_each_format_to_a_file_with_progress) {
    TempDir a("exp");
    auto s = makeSample(a.path());
    s.store.reset();
    for (auto fmt : kExportFormats) {
        const auto out = a.path() / (std::string("report") + formatExtension(fmt));
        int last = -1;
        bool monotonic = true;
        exportInspection(a.path(), fmt, out, [&](int done, int total) {
            EXPECT_EQ(total, 100);
            monotonic = monotonic && done >= last;
            last = done;
            return true;
        });
        EXPECT_TRUE(monotonic) << formatName(fmt);
        EXPECT_EQ(last, 100) << formatName(fmt);
        EXPECT_GT(std::filesystem::file_size(out), 100u) << formatName(fmt);
        EXPECT_FALSE(std::filesystem::exists(out.string() + ".partial"));
    }
    EXPECT_EQ(parseExportFormat("markdown"), ExportFormat::Markdown);
    EXPECT_FALSE(parseExportFormat("docx"));
}

TEST(Exporter, cancelling_leaves_no_file) {
    TempDir a("exp-cancel");
    { auto s = makeSample(a.path()); }
    const auto out = a.path() / "report.pdf";
    EXPECT_THROW(exportInspection(a.path(), ExportFormat::Pdf, out, [](int done, int) { return done < 40; }),
                 ExportCancelled);
    EXPECT_FALSE(std::filesystem::exists(out));
}
