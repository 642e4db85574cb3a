// The WAL of an inspection someone copies, loses or swaps (issue 21): inspection.sqlite alone
// holds what was committed, a missing WAL is named in the message, and another inspection's
// WAL beside the database is refused instead of replacing it.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/store/inspection_store.hpp"
#include "tests/core/store/test_util.hpp"

using namespace sitewalk::core;
using sitewalk::core::test::TempDir;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// The folder as a copy that took inspection.sqlite and frames/ but not the WAL would have it.
fs::path copyWithoutWal(const fs::path& dir, const fs::path& to) {
    fs::create_directories(to);
    fs::copy_file(dir / InspectionStore::kDatabaseName, to / InspectionStore::kDatabaseName);
    fs::copy(dir / "frames", to / "frames", fs::copy_options::recursive);
    return to;
}

}  // namespace

// Before, the whole inspection stayed in inspection.sqlite-wal until it was closed: a copy
// without it was empty, and opening it said "a database of another program".
TEST(StoreWal, a_copy_without_the_wal_holds_what_was_committed) {
    TempDir tmp;
    auto s = InspectionStore::create(tmp.path() / "live", test::sampleInfo());
    {
        auto fresh = InspectionStore::open(copyWithoutWal(s->dir(), tmp.path() / "at-once"), InspectionStore::Mode::ReadOnly);
        EXPECT_EQ(fresh->info().uuid, s->info().uuid);
    }
    const Id frame = s->addFrame(test::sampleFrame(1.0), test::fakeJpeg(100));
    FindingRecord f;
    f.title = "Open edge";
    f.frame_ids = {frame};
    s->addFinding(f);
    // The commits of the last second may still be in the WAL alone; the next commit after it
    // copies them into the database file.
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    s->setEnded(Timestamp::fromSeconds(2e9));
    auto copy = InspectionStore::open(copyWithoutWal(s->dir(), tmp.path() / "copy"));
    EXPECT_EQ(copy->integrityCheck(), "ok");
    EXPECT_EQ(copy->frameCount(), 1);
    ASSERT_EQ(copy->findings().size(), 1u);
    EXPECT_EQ(copy->findings()[0].title, "Open edge");
    EXPECT_TRUE(fs::exists(copy->absolute(copy->frames()[0].image_path)));
}

TEST(StoreWal, closing_copies_the_wal_in_even_while_a_reader_keeps_it_open) {
    TempDir tmp;
    const auto dir = tmp.path() / "i";
    {
        auto s = InspectionStore::create(dir, test::sampleInfo());
        s->addFrame(test::sampleFrame(1.0), test::fakeJpeg(100));
    }
    EXPECT_FALSE(fs::exists(dir / "inspection.sqlite-wal")) << "the last connection closed";
    auto s = InspectionStore::open(dir);
    auto reader = InspectionStore::open(dir, InspectionStore::Mode::ReadOnly);  // open after the writer closes
    s->addFrame(test::sampleFrame(2.0), test::fakeJpeg(100));
    s.reset();
    EXPECT_EQ(InspectionStore::open(copyWithoutWal(dir, tmp.path() / "copy"))->frameCount(), 2);
}

// A database file without the WAL that held everything (a copy made by an earlier SiteWalk, or
// a WAL lost since) was said to be "a database of another program".
TEST(StoreWal, a_database_whose_wal_is_missing_says_so) {
    TempDir tmp;
    std::ofstream(tmp.path() / InspectionStore::kDatabaseName, std::ios::binary);  // empty, as such copies were
    for (auto mode : {InspectionStore::Mode::ReadWrite, InspectionStore::Mode::ReadOnly}) {
        try {
            InspectionStore::open(tmp.path(), mode);
            FAIL() << "opened an empty database";
        } catch (const StoreError& e) {
            const std::string m = e.what();
            EXPECT_EQ(e.kind(), StoreError::Kind::NotAnInspection);
            EXPECT_NE(m.find("holds no inspection yet: what was saved is in inspection.sqlite-wal, which is missing"),
                      std::string::npos) << m;
            EXPECT_NE(m.find("copy it again with every inspection.sqlite* file"), std::string::npos) << m;
            EXPECT_EQ(m.find("another program"), std::string::npos) << m;
        }
    }
}

// SQLite applies any WAL beside the database: another inspection's WAL made this one read as
// that one, and the next checkpoint wrote it in for good.
TEST(StoreWal, another_inspections_wal_beside_the_database_is_refused_and_nothing_changes) {
    TempDir tmp;
    const auto a = tmp.path() / "a", b = tmp.path() / "b";
    auto info = test::sampleInfo();
    info.site = "Site A";
    std::string uuid_a;
    {
        auto s = InspectionStore::create(a, info);
        uuid_a = s->info().uuid;
    }
    info.site = "Site B";
    { InspectionStore::create(b, info); }
    // Inspection B being written by a program that checkpoints nothing: its WAL holds its record.
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open((b / "inspection.sqlite").c_str(), &db), SQLITE_OK);
    sqlite3_exec(db, "PRAGMA wal_autocheckpoint=0; UPDATE inspection SET site = 'Site B, later' WHERE id = 1;",
                 nullptr, nullptr, nullptr);
    ASSERT_GT(fs::file_size(b / "inspection.sqlite-wal"), 0u);
    fs::copy_file(b / "inspection.sqlite-wal", a / "inspection.sqlite-wal");
    sqlite3_close(db);
    const std::string before = slurp(a / "inspection.sqlite");

    for (auto mode : {InspectionStore::Mode::ReadWrite, InspectionStore::Mode::ReadOnly}) {
        try {
            auto s = InspectionStore::open(a, mode);
            ADD_FAILURE() << "opened A with B's WAL as " << s->info().site;
        } catch (const StoreError& e) {
            const std::string m = e.what();
            EXPECT_EQ(e.kind(), StoreError::Kind::Corrupt);
            EXPECT_NE(m.find("inspection.sqlite-wal belongs to another inspection"), std::string::npos) << m;
            EXPECT_NE(m.find("Move inspection.sqlite-wal and inspection.sqlite-shm out of the folder"), std::string::npos)
                << m;
        }
    }
    EXPECT_EQ(slurp(a / "inspection.sqlite"), before);
    fs::remove(a / "inspection.sqlite-wal");
    fs::remove(a / "inspection.sqlite-shm");
    auto s = InspectionStore::open(a);
    EXPECT_EQ(s->info().uuid, uuid_a);
    EXPECT_EQ(s->info().site, "Site A");
}
