#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <fstream>

#include "core/store/inspection_store.hpp"
#include "core/store/schema.hpp"
#include "tests/core/store/store_test_helpers.hpp"

using namespace sitewalk::core;
using sitewalk::core::test::TempDir;

using namespace sitewalk::core::test;

TEST(InspectionStore, CreateMakesFolderWithDatabaseInWalModeAndForeignKeys) {
    TempDir tmp;
    auto s = InspectionStore::create(tmp.path() / "insp", test::sampleInfo());
    EXPECT_TRUE(std::filesystem::is_regular_file(tmp.path() / "insp" / "inspection.sqlite"));
    EXPECT_TRUE(std::filesystem::is_directory(tmp.path() / "insp" / "frames"));
    sqlite3_stmt* st = nullptr;
    sqlite3_prepare_v2(s->handle(), "PRAGMA journal_mode", -1, &st, nullptr);
    ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
    EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(st, 0)), "wal");
    sqlite3_finalize(st);
    sqlite3_prepare_v2(s->handle(), "PRAGMA foreign_keys", -1, &st, nullptr);
    ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
    EXPECT_EQ(sqlite3_column_int(st, 0), 1);
    sqlite3_finalize(st);
    EXPECT_EQ(s->schemaVersion(), InspectionStore::kSchemaVersion);
}

TEST(InspectionStore, InspectionInfoRoundTripsWithSettingsSnapshot) {
    TempDir tmp;
    auto info = test::sampleInfo();
    info.settings_json = R"({"fps":1})";
    {
        auto s = InspectionStore::create(tmp.path() / "i", info);
        s->setEnded(Timestamp{123456789});
    }
    auto s = InspectionStore::open(tmp.path() / "i");
    const auto back = s->info();
    EXPECT_EQ(back.site, "Test site");
    EXPECT_EQ(back.settings_json, R"({"fps":1})");
    EXPECT_EQ(back.uuid.size(), 36u);
    ASSERT_TRUE(back.ended_at);
    EXPECT_EQ(back.ended_at->ns, 123456789);
}

// The source kind is an enum in the program and its spelling only in SQL: each one comes
// back as it went in, and a spelling SiteWalk never writes is refused in plain words.
TEST(InspectionStore, source_kind_round_trips_and_an_unknown_one_is_refused_as_corrupt) {
    TempDir tmp;
    int n = 0;
    for (SourceKind kind : {SourceKind::Simulator, SourceKind::Go2, SourceKind::Video, SourceKind::Camera,
                            SourceKind::Import}) {
        auto info = test::sampleInfo();
        info.source_kind = kind;
        const auto dir = tmp.path() / ("k" + std::to_string(n++));
        InspectionStore::create(dir, info);
        EXPECT_EQ(InspectionStore::open(dir, InspectionStore::Mode::ReadOnly)->info().source_kind, kind);
        EXPECT_EQ(fromString<SourceKind>(toString(kind)), kind);
    }
    EXPECT_FALSE(fromString<SourceKind>("Simulator")) << "the spelling is exact";
    auto s = InspectionStore::open(tmp.path() / "k0");
    ASSERT_EQ(sqlite3_exec(s->handle(), "UPDATE inspection SET source_kind = 'drone'", nullptr, nullptr, nullptr), SQLITE_OK);
    try {
        s->info();
        FAIL() << "an unknown source kind was read";
    } catch (const StoreError& e) {
        EXPECT_EQ(e.kind(), StoreError::Kind::Corrupt);
        EXPECT_NE(std::string(e.what()).find("drone"), std::string::npos) << e.what();
    }
}

TEST(InspectionStore, FramesKeepPoseAndImageFile) {
    TempDir tmp;
    auto s = InspectionStore::create(tmp.path() / "i", test::sampleInfo());
    const auto f = test::sampleFrame(1.5);
    const auto bytes = test::fakeJpeg(50);
    const Id id = s->addFrame(f, bytes);
    const auto back = s->frame(id);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->index, 0);
    EXPECT_EQ(back->stamp.ns, f.stamp.ns);
    ASSERT_TRUE(back->pose);
    EXPECT_TRUE(back->pose->isApprox(*f.pose, 1e-9));
    EXPECT_NE(back->image_path.find("t0000001.500s"), std::string::npos);  // time stamp in the name
    std::ifstream in(s->absolute(back->image_path), std::ios::binary);
    std::vector<std::uint8_t> read((std::istreambuf_iterator<char>(in)), {});
    EXPECT_EQ(read, bytes);
    EXPECT_EQ(s->addFrame(test::sampleFrame(2.0), bytes), id + 1);
    EXPECT_EQ(s->nextFrameIndex(), 2);
}

TEST(InspectionStore, DuplicateFrameIndexIsRefusedAndLeavesNoImage) {
    TempDir tmp;
    auto s = InspectionStore::create(tmp.path() / "i", test::sampleInfo());
    auto f = test::sampleFrame(1.0);
    f.index = 3;
    s->addFrame(f, test::fakeJpeg(10));
    f.stamp = Timestamp::fromSeconds(9.0);
    EXPECT_THROW(s->addFrame(f, test::fakeJpeg(10)), StoreError);
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(tmp.path() / "i" / "frames")) files += e.is_regular_file();
    EXPECT_EQ(files, 1);
}

TEST(InspectionStore, TraceFromFindingReachesFramesRulesClausesCaptionAndImage) {
    TempDir tmp;
    auto s = InspectionStore::create(tmp.path() / "i", test::sampleInfo());
    const auto p = writeFullChain(*s, 1.0);
    const auto t = s->traceFinding(p.finding);
    EXPECT_EQ(t.finding.title, "Unsecured ladder");
    ASSERT_EQ(t.clauses.size(), 1u);
    EXPECT_EQ(t.clauses[0].title, "Ladders.");
    ASSERT_EQ(t.frames.size(), 1u);
    const auto& fr = t.frames[0];
    EXPECT_EQ(fr.frame.id, p.frame);
    ASSERT_TRUE(fr.caption);
    EXPECT_EQ(fr.caption->text, "A ladder leans on a machine next to bricks.");
    ASSERT_TRUE(fr.retrieval);
    EXPECT_EQ(fr.retrieval->clauses.size(), 2u);
    EXPECT_EQ(fr.retrieval->clauses[0].clause_id, "1926.1053(b)(1)");
    EXPECT_DOUBLE_EQ(fr.retrieval->clauses[0].score, 7.5);
    ASSERT_TRUE(fr.rules);
    EXPECT_EQ(fr.rules->rules.size(), 2u);
    EXPECT_EQ(fr.rules->caption_id, p.caption);
    EXPECT_EQ(fr.rules->retrieval_id, p.retrieval);
    ASSERT_TRUE(fr.assessment);
    EXPECT_EQ(fr.assessment->severity, 5);
    EXPECT_EQ(fr.assessment->rule_set_id, p.rules);
    ASSERT_TRUE(fr.assessment->cited_rule_id);
    EXPECT_EQ(s->rule(*fr.assessment->cited_rule_id)->principle, "Ladders need stable support");
    EXPECT_EQ(fr.clauses.size(), 2u);
    EXPECT_EQ(fr.calls.size(), 3u);
    EXPECT_EQ(fr.finding_ids, std::vector<Id>{p.finding});
    EXPECT_TRUE(std::filesystem::exists(s->absolute(fr.frame.image_path)));
}

TEST(InspectionStore, RerunAddsArtifactsAndLatestWins) {
    TempDir tmp;
    auto s = InspectionStore::create(tmp.path() / "i", test::sampleInfo());
    const auto p = writeFullChain(*s, 1.0);
    s->addAssessment({0, p.frame, p.rules, AssessmentStatus::Ok, 2, SafetyLabel::Safe, "Second look: fine.", std::nullopt,
                      std::nullopt, std::nullopt});
    EXPECT_EQ(s->latestAssessment(p.frame)->label, SafetyLabel::Safe);
    const auto all = s->latestAssessments();
    ASSERT_EQ(all.size(), 1u);
    EXPECT_EQ(all[0].reason, "Second look: fine.");
}

TEST(InspectionStore, AssessmentOutsideSeverityRangeIsRefused) {
    TempDir tmp;
    auto s = InspectionStore::create(tmp.path() / "i", test::sampleInfo());
    const Id f = s->addFrame(test::sampleFrame(1), test::fakeJpeg(5));
    EXPECT_THROW(s->addAssessment({0, f, std::nullopt, AssessmentStatus::Ok, 7, SafetyLabel::Unsafe, "x", std::nullopt,
                                   std::nullopt, std::nullopt}),
                 StoreError);
    EXPECT_NO_THROW(s->addAssessment({0, f, std::nullopt, AssessmentStatus::Failed, 0, std::nullopt, "", std::nullopt,
                                      std::nullopt, std::nullopt}));
}

TEST(InspectionStore, ArtifactForUnknownFrameIsRefusedByForeignKey) {
    TempDir tmp;
    auto s = InspectionStore::create(tmp.path() / "i", test::sampleInfo());
    EXPECT_THROW(s->addCaption({0, 999, "ghost", std::nullopt}), StoreError);
}

TEST(InspectionStore, FindingEditsAreLoggedFieldByField) {
    TempDir tmp;
    auto s = InspectionStore::create(tmp.path() / "i", test::sampleInfo());
    const auto p = writeFullChain(*s, 1.0);
    auto f = *s->finding(p.finding);
    f.status = FindingStatus::Confirmed;
    f.corrective_action = "Tie off the ladder";
    f.clause_ids.push_back("1926.25(a)");
    s->updateFinding(f, "ana");
    const auto log = s->auditLog();
    ASSERT_EQ(log.size(), 3u);
    EXPECT_EQ(log[0].field, "status");
    EXPECT_EQ(log[0].old_value, "open");
    EXPECT_EQ(log[0].new_value, "confirmed");
    EXPECT_EQ(log[0].who, "ana");
    EXPECT_EQ(log[1].field, "corrective_action");
    EXPECT_EQ(log[2].field, "clauses");
    EXPECT_EQ(s->finding(p.finding)->clause_ids.size(), 2u);
}

TEST(InspectionStore, OverrideIsKeptBesideTheModelVerdictAndAudited) {
    TempDir tmp;
    auto s = InspectionStore::create(tmp.path() / "i", test::sampleInfo());
    const auto p = writeFullChain(*s, 1.0);
    s->setOverride({p.frame, SafetyLabel::Safe, "It is a water container", "ana", {}});
    EXPECT_EQ(s->latestAssessment(p.frame)->label, SafetyLabel::Unsafe);
    EXPECT_EQ(s->override_(p.frame)->label, SafetyLabel::Safe);
    EXPECT_EQ(s->traceFrame(p.frame).override_->reason, "It is a water container");
    s->clearOverride(p.frame, "ana");
    EXPECT_FALSE(s->override_(p.frame));
    const auto log = s->auditLog();
    ASSERT_EQ(log.size(), 2u);
    EXPECT_EQ(log[1].old_value, "safe");
}

TEST(InspectionStore, TransactionRollsBackEverythingOnError) {
    TempDir tmp;
    auto s = InspectionStore::create(tmp.path() / "i", test::sampleInfo());
    EXPECT_THROW(s->transaction([&] {
        s->addFrameRecord(test::sampleFrame(1));
        throw std::runtime_error("boom");
    }), std::runtime_error);
    EXPECT_EQ(s->frameCount(), 0);
}

TEST(InspectionStore, ADeletedFindingsIdIsNeverGivenToTheNextOne) {
    TempDir tmp;
    auto s = InspectionStore::create(tmp.path() / "i", test::sampleInfo());
    FindingRecord f;
    f.title = "Open edge";
    const Id first = s->addFinding(f);
    const Id newest = s->addFinding(f);
    s->deleteFinding(newest, "ana");
    const Id next = s->addFinding(f);
    EXPECT_GT(next, newest);
    EXPECT_NE(next, first);
    // The audit entry of the deleted finding still names only the deleted one.
    int entries_for_newest = 0;
    for (const auto& e : s->auditLog()) entries_for_newest += (e.entity == AuditEntity::Finding && e.entity_id == newest);
    EXPECT_EQ(entries_for_newest, 1);
    EXPECT_FALSE(s->finding(newest).has_value());
}

TEST(InspectionStore, AssessmentKeepsItsHazardCategory) {
    TempDir tmp;
    auto s = InspectionStore::create(tmp.path() / "i", test::sampleInfo());
    const Id frame = s->addFrameRecord(test::sampleFrame(0));
    AssessmentRecord a;
    a.frame_id = frame;
    a.severity = 4;
    a.label = SafetyLabel::Unsafe;
    a.reason = "worker at an open edge without a guardrail";
    a.category = HazardCategory::Falls;
    s->addAssessment(a);
    ASSERT_TRUE(s->latestAssessment(frame).has_value());
    EXPECT_EQ(s->latestAssessment(frame)->category, HazardCategory::Falls);
    ASSERT_EQ(s->latestAssessments().size(), 1u);
    EXPECT_EQ(s->latestAssessments()[0].category, HazardCategory::Falls);
}

TEST(InspectionStore, ReadOnlyOpenReadsButRefusesWrites) {
    TempDir tmp;
    { writeFullChain(*InspectionStore::create(tmp.path() / "i", test::sampleInfo()), 1.0); }
    auto s = InspectionStore::open(tmp.path() / "i", InspectionStore::Mode::ReadOnly);
    EXPECT_EQ(s->frameCount(), 1);
    EXPECT_EQ(s->findings().size(), 1u);
    try {
        s->addFrameRecord(test::sampleFrame(3));
        FAIL() << "write on a read-only store must throw";
    } catch (const StoreError& e) {
        EXPECT_EQ(e.kind(), StoreError::Kind::ReadOnly);
    }
}

TEST(InspectionStore, SkippedFramesAreKeptWithTheirReasonAndShowInTheTrace) {
    TempDir tmp;
    Id first = 0, second = 0, third = 0;
    {
        auto s = InspectionStore::create(tmp.path() / "i", test::sampleInfo());
        first = s->addFrame(test::sampleFrame(1), test::fakeJpeg(10));
        second = s->addFrame(test::sampleFrame(2), test::fakeJpeg(10));
        third = s->addFrame(test::sampleFrame(3), test::fakeJpeg(10));
        s->markSkipped(third, "near-duplicate of frame 2");
        s->markSkipped(second, "near-duplicate of frame 1");
        s->markSkipped(second, "near-duplicate of frame 1 (again)");  // a re-run keeps one row
        EXPECT_FALSE(s->skip(first).has_value());
    }
    // A reopened inspection (the console opens read-only) still knows which frames were skipped.
    auto s = InspectionStore::open(tmp.path() / "i", InspectionStore::Mode::ReadOnly);
    const auto skips = s->skips();
    ASSERT_EQ(skips.size(), 2u);
    EXPECT_EQ(skips[0].frame_id, second);  // frame order, not the order they were marked
    EXPECT_EQ(skips[0].reason, "near-duplicate of frame 1 (again)");
    EXPECT_GT(skips[0].at.ns, 0);
    EXPECT_EQ(skips[1].frame_id, third);
    ASSERT_TRUE(s->skip(third).has_value());
    EXPECT_EQ(s->skip(third)->reason, "near-duplicate of frame 2");
    const FrameTrace t = s->traceFrame(third);
    ASSERT_TRUE(t.skip.has_value());
    EXPECT_EQ(t.skip->reason, "near-duplicate of frame 2");
    EXPECT_FALSE(t.assessment.has_value());
    EXPECT_FALSE(s->traceFrame(first).skip.has_value());
    EXPECT_EQ(s->integrityCheck(), "ok");
}

TEST(InspectionStore, FrameTruthIsKeptApartFromTheFrameAndReadInFrameOrder) {
    TempDir tmp;
    Id late = 0, early = 0, bare = 0;
    Pose3 true_pose = toPose3({4.0, -1.5, 0.3}, 1.2);
    {
        auto s = InspectionStore::create(tmp.path() / "i", test::sampleInfo());
        auto f = test::sampleFrame(1);
        f.index = 5;  // added first, but later in capture order
        late = s->addFrameRecord(f);
        f.index = 2;
        early = s->addFrameRecord(f);
        f.index = 3;
        bare = s->addFrameRecord(f);
        s->setFrameTruth({late, std::nullopt, SafetyLabel::Safe, {}});
        s->setFrameTruth({early, true_pose, SafetyLabel::Unsafe, {"ladder_1", "cord_2"}});
        s->setFrameTruth({late, std::nullopt, SafetyLabel::Unsafe, {"edge_3"}});  // replaces the first
        try {
            s->setFrameTruth({999, std::nullopt, SafetyLabel::Safe, {}});
            FAIL() << "truth for a frame that does not exist must be refused";
        } catch (const StoreError& e) {
            EXPECT_EQ(e.kind(), StoreError::Kind::Invalid);
        }
        // Nothing of the truth is in the frame record or its table.
        EXPECT_FALSE(hasColumn(s->handle(), "frames", "gt_label"));
        EXPECT_FALSE(hasColumn(s->handle(), "frames", "gt_hazards"));
    }
    auto s = InspectionStore::open(tmp.path() / "i", InspectionStore::Mode::ReadOnly);
    const auto all = s->frameTruths();
    ASSERT_EQ(all.size(), 2u);
    EXPECT_EQ(all[0].frame_id, early);  // index 2 before index 5
    EXPECT_EQ(all[0].label, SafetyLabel::Unsafe);
    EXPECT_EQ(all[0].hazards, (std::vector<std::string>{"ladder_1", "cord_2"}));
    ASSERT_TRUE(all[0].pose.has_value());
    EXPECT_TRUE(all[0].pose->isApprox(true_pose, 1e-12));
    EXPECT_EQ(all[1].frame_id, late);
    EXPECT_EQ(all[1].label, SafetyLabel::Unsafe);
    EXPECT_EQ(all[1].hazards, std::vector<std::string>{"edge_3"});
    EXPECT_FALSE(all[1].pose.has_value());
    ASSERT_TRUE(s->frameTruth(late).has_value());
    EXPECT_EQ(s->frameTruth(late)->hazards, std::vector<std::string>{"edge_3"});
    EXPECT_FALSE(s->frameTruth(bare).has_value());
    EXPECT_FALSE(s->frameTruth(999).has_value());
}

TEST(InspectionStore, AFramesTruthGoesWithTheFrame) {
    TempDir tmp;
    auto s = InspectionStore::create(tmp.path() / "i", test::sampleInfo());
    const Id kept = s->addFrameRecord(test::sampleFrame(1));
    const Id gone = s->addFrameRecord(test::sampleFrame(2));
    s->setFrameTruth({kept, std::nullopt, SafetyLabel::Safe, {}});
    s->setFrameTruth({gone, std::nullopt, SafetyLabel::Unsafe, {"A1"}});
    ASSERT_EQ(sqlite3_exec(s->handle(), ("DELETE FROM frames WHERE id = " + std::to_string(gone)).c_str(), nullptr,
                           nullptr, nullptr),
              SQLITE_OK);
    ASSERT_EQ(s->frameTruths().size(), 1u);
    EXPECT_EQ(s->frameTruths()[0].frame_id, kept);
}

TEST(InspectionStore, SafetyLabelsAreSpelledAsInSqlAndJson) {
    EXPECT_STREQ(toString(SafetyLabel::Safe), "safe");
    EXPECT_STREQ(toString(SafetyLabel::Unsafe), "unsafe");
    EXPECT_EQ(fromString<SafetyLabel>("safe"), SafetyLabel::Safe);
    EXPECT_EQ(fromString<SafetyLabel>("unsafe"), SafetyLabel::Unsafe);
    EXPECT_FALSE(fromString<SafetyLabel>("Unsafe").has_value());
    EXPECT_FALSE(fromString<SafetyLabel>("").has_value());
}

// Where a hazard is: B3's box in the frame, the place the report stage finds on the map, a
// finding's place (edited like any field, in the audit log), and the simulator's views.
TEST(InspectionStore, BoxesAndPlacesStayWithTheirRecords) {
    TempDir tmp;
    auto s = InspectionStore::create(tmp.path() / "insp", test::sampleInfo());
    const Pipeline p = writeFullChain(*s, 1.0);

    AssessmentRecord a = *s->latestAssessment(p.frame);
    EXPECT_FALSE(a.box.has_value());
    EXPECT_FALSE(a.place.has_value());
    a.box = ImageBox::checked(0.25, 0.5, 0.5, 0.875);
    ASSERT_TRUE(a.box.has_value());
    HazardPlace place;
    place.kind = PlacementKind::Floor;
    place.position = {3.5, -1.25, -0.32};
    place.bearing = Eigen::Vector3d(1, -0.5, -0.2).normalized();
    place.uncertainty_m = 0.4;
    a.place = place;
    const Id with_box = s->addAssessment(a);
    auto back = s->latestAssessment(p.frame);
    ASSERT_TRUE(back && back->box && back->place);
    EXPECT_EQ(back->id, with_box);
    EXPECT_DOUBLE_EQ(back->box->x0, 0.25);
    EXPECT_DOUBLE_EQ(back->box->y1, 0.875);
    EXPECT_EQ(back->place->kind, PlacementKind::Floor);
    EXPECT_DOUBLE_EQ(back->place->position.y(), -1.25);
    EXPECT_NEAR(back->place->bearing.norm(), 1.0, 1e-12);
    EXPECT_DOUBLE_EQ(back->place->uncertainty_m, 0.4);

    // The report stage places it again (a better map), or forgets the place.
    place.kind = PlacementKind::Map;
    place.position.x() = 3.0;
    s->setAssessmentPlace(with_box, place);
    EXPECT_EQ(s->latestAssessments().front().place->kind, PlacementKind::Map);
    EXPECT_DOUBLE_EQ(s->latestAssessments().front().place->position.x(), 3.0);
    s->setAssessmentPlace(with_box, std::nullopt);
    EXPECT_FALSE(s->latestAssessment(p.frame)->place.has_value());
    EXPECT_TRUE(s->latestAssessment(p.frame)->box.has_value());

    // A finding's place, and an edit of it in the audit log.
    FindingRecord f = *s->finding(p.finding);
    EXPECT_FALSE(f.place.has_value());
    f.place = place;
    s->updateFinding(f, "inspector");
    ASSERT_TRUE(s->finding(p.finding)->place.has_value());
    EXPECT_DOUBLE_EQ(s->finding(p.finding)->place->position.x(), 3.0);
    const auto log = s->auditLog();
    const auto edit = std::find_if(log.begin(), log.end(), [](const AuditEntry& e) { return e.field == "place"; });
    ASSERT_NE(edit, log.end());
    EXPECT_EQ(edit->old_value, "");
    EXPECT_EQ(edit->new_value.rfind("map 3.00 -1.25 -0.32", 0), 0u) << edit->new_value;

    // The simulator's views: a box and a place per hazard in view.
    FrameTruth truth = *s->frameTruth(p.frame);
    truth.views = {{"A1", ImageBox::checked(0.1, 0.2, 0.3, 0.4), Eigen::Vector3d(1, 2, 0)},
                   {"A4", std::nullopt, Eigen::Vector3d(-4, 0.5, 0.1)}};
    s->setFrameTruth(truth);
    const auto views = s->frameTruth(p.frame)->views;
    ASSERT_EQ(views.size(), 2u);
    EXPECT_EQ(views[0].hazard_id, "A1");
    ASSERT_TRUE(views[0].box.has_value());
    EXPECT_DOUBLE_EQ(views[0].box->x1, 0.3);
    EXPECT_FALSE(views[1].box.has_value());
    ASSERT_TRUE(views[1].position.has_value());
    EXPECT_DOUBLE_EQ(views[1].position->x(), -4.0);
}

// The map file a reader uses: the newest recorded one of its kind that is a file inside the
// folder; a recorded path outside it, or a file since deleted, is passed over.
TEST(InspectionStore, LatestMapFileIsTheNewestRecordedFileInsideTheFolder) {
    TempDir tmp;
    auto s = InspectionStore::create(tmp.path() / "insp", test::sampleInfo());
    EXPECT_TRUE(s->latestMapFile(MapFileKind::OctomapBt).empty());
    std::filesystem::create_directories(s->dir() / "maps" / "a");
    std::ofstream(s->dir() / "maps" / "a" / "map.bt") << "x";
    std::ofstream(tmp.path() / "outside.bt") << "x";
    s->addMapFile({0, MapFileKind::OctomapBt, "maps/a/map.bt", wallNow()});
    s->addMapFile({0, MapFileKind::OctomapBt, "../outside.bt", wallNow()});
    s->addMapFile({0, MapFileKind::OctomapBt, "maps/b/map.bt", wallNow()});  // never written
    s->addMapFile({0, MapFileKind::PointsPcd, "maps/a/map.bt", wallNow()});
    EXPECT_EQ(std::filesystem::weakly_canonical(s->latestMapFile(MapFileKind::OctomapBt)),
              std::filesystem::weakly_canonical(s->dir() / "maps" / "a" / "map.bt"));
    EXPECT_TRUE(s->latestMapFile(MapFileKind::PoseGraphJson).empty());
}

// The outbox is transactional: an event exists exactly when what it announces was committed.
// A report stored in a transaction that rolls back leaves no event; one that commits leaves one,
// written at the commit so it counts the findings stored with it.
TEST(InspectionStore, AWebhookEventIsCommittedWithWhatItAnnouncesOrNotAtAll) {
    TempDir tmp;
    auto s = InspectionStore::create(tmp.path() / "insp", test::sampleInfo());
    EXPECT_THROW(s->transaction([&] {
        s->addReport({0, ReportFormat::Formal, "lost", std::nullopt, wallNow()});
        throw std::runtime_error("B4 failed half-way");
    }),
                 std::runtime_error);
    EXPECT_TRUE(s->webhookEvents().empty());
    EXPECT_FALSE(s->latestReport());

    Id finding = 0;
    s->transaction([&] {
        const Id report = s->addReport({0, ReportFormat::Checklist, "kept", std::nullopt, wallNow()});
        FindingRecord f;
        f.report_id = report;
        f.title = "Open edge";
        f.severity = 5;
        finding = s->addFinding(f);
    });
    auto events = s->webhookEvents();
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].type, WebhookEvent::ReportReady);
    EXPECT_EQ(events[0].state, DeliveryState::Held);  // no webhook set
    EXPECT_NE(events[0].body.find("\"findings\":1"), std::string::npos) << events[0].body;
    EXPECT_NE(events[0].body.find("\"format\":\"checklist\""), std::string::npos) << events[0].body;

    // A status change that rolls back with its transaction leaves no event either.
    EXPECT_THROW(s->transaction([&] {
        auto f = *s->finding(finding);
        f.status = FindingStatus::Resolved;
        s->updateFinding(f, "ana");
        throw std::runtime_error("undo");
    }),
                 std::runtime_error);
    EXPECT_EQ(s->webhookEvents().size(), 1u);
    EXPECT_EQ(s->finding(finding)->status, FindingStatus::Open);
}

// Two senders (the console and the CLI) never take the same attempt: a claim only holds when
// the event is as the claimer read it. The lease keeps it from others until the attempt ends.
TEST(InspectionStore, AWebhookEventIsClaimedByOneSenderAtATime) {
    TempDir tmp;
    auto a = InspectionStore::create(tmp.path() / "insp", test::sampleInfo());
    a->setWebhook({"http://127.0.0.1:9/x", false, wallNow()});
    a->addReport({0, ReportFormat::Formal, "r", std::nullopt, wallNow()});
    auto b = InspectionStore::open(tmp.path() / "insp");
    const Timestamp now = wallNow();
    const auto seen_a = a->nextDueWebhookEvent(now), seen_b = b->nextDueWebhookEvent(now);
    ASSERT_TRUE(seen_a && seen_b);
    EXPECT_TRUE(a->claimWebhookEvent(*seen_a, now + 10.0, now + 20.0));
    EXPECT_FALSE(b->claimWebhookEvent(*seen_b, now + 10.0, now + 20.0));
    EXPECT_FALSE(b->nextDueWebhookEvent(now + 15.0));  // leased; its retry comes at +20 s
    EXPECT_TRUE(b->nextDueWebhookEvent(now + 21.0));
    b->webhookEventsDueNow(now + 1.0);                 // a success elsewhere does not break the lease
    EXPECT_FALSE(b->nextDueWebhookEvent(now + 1.0));
    a->webhookRetryLater(seen_a->id, "refused", std::nullopt, now + 5.0);
    const auto e = *b->webhookEvent(seen_a->id);
    EXPECT_EQ(e.attempts, 1);
    EXPECT_EQ(e.lease_until.ns, 0);
    EXPECT_EQ(e.next_attempt, now + 5.0);
    EXPECT_EQ(e.last_error, "refused");
    b->webhookEventsDueNow(now + 1.0);
    EXPECT_TRUE(b->nextDueWebhookEvent(now + 1.0));
}
