// Opening what is not a usable inspection: a clear error, and nothing overwritten.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "core/store/inspection_store.hpp"
#include "tests/core/store/test_util.hpp"

using namespace sitewalk::core;
using sitewalk::core::test::TempDir;

namespace {

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

StoreError::Kind openError(const std::filesystem::path& dir, std::string* message = nullptr,
                           InspectionStore::Mode mode = InspectionStore::Mode::ReadWrite) {
    try {
        InspectionStore::open(dir, mode);
    } catch (const StoreError& e) {
        if (message) *message = e.what();
        return e.kind();
    }
    ADD_FAILURE() << "open(" << dir << ") did not fail";
    return StoreError::Kind::Io;
}

}  // namespace

TEST(StoreBadInput, FolderWithoutDatabaseIsNotAnInspection) {
    TempDir tmp;
    std::string msg;
    EXPECT_EQ(openError(tmp.path(), &msg), StoreError::Kind::NotAnInspection);
    EXPECT_NE(msg.find("not a SiteWalk inspection"), std::string::npos) << msg;
    EXPECT_EQ(openError(tmp.path() / "missing"), StoreError::Kind::NotAnInspection);
}

TEST(StoreBadInput, GarbageDatabaseFileIsRefusedAndLeftUntouched) {
    TempDir tmp;
    const auto file = tmp.path() / "inspection.sqlite";
    std::ofstream(file) << "this is not a database, just text that someone saved here\n";
    const std::string before = slurp(file);
    EXPECT_EQ(openError(tmp.path()), StoreError::Kind::NotAnInspection);
    EXPECT_EQ(slurp(file), before);
}

TEST(StoreBadInput, SqliteDatabaseOfAnotherProgramIsRefused) {
    TempDir tmp;
    sqlite3* db = nullptr;
    sqlite3_open((tmp.path() / "inspection.sqlite").c_str(), &db);
    sqlite3_exec(db, "CREATE TABLE notes (t TEXT); INSERT INTO notes VALUES ('mine');", nullptr, nullptr, nullptr);
    sqlite3_close(db);
    const std::string before = slurp(tmp.path() / "inspection.sqlite");
    std::string msg;
    EXPECT_EQ(openError(tmp.path(), &msg), StoreError::Kind::NotAnInspection);
    EXPECT_NE(msg.find("another program"), std::string::npos) << msg;
    EXPECT_EQ(slurp(tmp.path() / "inspection.sqlite"), before);
}

TEST(StoreBadInput, NewerSchemaIsRefusedWithoutChangingTheFile) {
    TempDir tmp;
    const auto dir = tmp.path() / "i";
    { InspectionStore::create(dir, test::sampleInfo()); }
    {
        sqlite3* db = nullptr;
        sqlite3_open((dir / "inspection.sqlite").c_str(), &db);
        sqlite3_exec(db, "PRAGMA user_version = 99; PRAGMA wal_checkpoint(TRUNCATE);", nullptr, nullptr, nullptr);
        sqlite3_close(db);
    }
    const std::string before = slurp(dir / "inspection.sqlite");
    std::string msg;
    EXPECT_EQ(openError(dir, &msg), StoreError::Kind::NewerSchema);
    EXPECT_NE(msg.find("newer SiteWalk"), std::string::npos) << msg;
    EXPECT_EQ(slurp(dir / "inspection.sqlite"), before);
}

TEST(StoreBadInput, CreateRefusesAFolderThatHoldsOtherFiles) {
    TempDir tmp;
    std::ofstream(tmp.path() / "report.docx") << "someone's work";
    try {
        InspectionStore::create(tmp.path(), test::sampleInfo());
        FAIL();
    } catch (const StoreError& e) {
        EXPECT_EQ(e.kind(), StoreError::Kind::Invalid);
        EXPECT_NE(std::string(e.what()).find("not empty"), std::string::npos);
    }
    EXPECT_EQ(slurp(tmp.path() / "report.docx"), "someone's work");
    EXPECT_FALSE(std::filesystem::exists(tmp.path() / "inspection.sqlite"));
}

// Root ignores file permissions, so the read-only checks run as 'nobody' in a child.
TEST(StoreBadInput, ReadOnlyFolderGivesClearErrorForWritingAndStillOpensForReading) {
    TempDir tmp;
    const auto dir = tmp.path() / "i";
    {
        auto s = InspectionStore::create(dir, test::sampleInfo());
        s->addFrame(test::sampleFrame(1), test::fakeJpeg(10));
    }
    {   // leave no WAL behind, as a copied inspection would be
        sqlite3* db = nullptr;
        sqlite3_open((dir / "inspection.sqlite").c_str(), &db);
        sqlite3_exec(db, "PRAGMA wal_checkpoint(TRUNCATE)", nullptr, nullptr, nullptr);
        sqlite3_close(db);
    }
    namespace fs = std::filesystem;
    fs::permissions(tmp.path(), fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                    fs::perms::others_read | fs::perms::others_exec);
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                             fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
    for (const auto& e : fs::recursive_directory_iterator(dir))
        fs::permissions(e.path(), fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write,
                        fs::perm_options::remove);
    const std::string before = slurp(dir / "inspection.sqlite");

    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        if (::geteuid() == 0 && ::setuid(65534) != 0) ::_exit(20);
        try {
            InspectionStore::open(dir);
            ::_exit(21);
        } catch (const StoreError& e) {
            if (e.kind() != StoreError::Kind::ReadOnly) ::_exit(22);
            if (std::string(e.what()).find("read-only") == std::string::npos) ::_exit(23);
        }
        try {
            auto s = InspectionStore::open(dir, InspectionStore::Mode::ReadOnly);
            ::_exit(s->frameCount() == 1 ? 0 : 24);
        } catch (...) {
            ::_exit(25);
        }
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "exit code names the failed check (see the child's code)";
    EXPECT_EQ(slurp(dir / "inspection.sqlite"), before);
}

// Someone else's store may hold text that is not UTF-8; deleting such a finding (its audit entry
// is a JSON snapshot) threw nlohmann's type_error 316 and left the finding in place.
TEST(StoreBadInput, AFindingWhoseTextIsNotUtf8CanBeEditedAndDeleted) {
    TempDir tmp;
    auto s = InspectionStore::create(tmp.path() / "i", test::sampleInfo());
    s->upsertClause({"1926.501\xC3", "1926.501", "Duty to have fall protection", ""});
    s->upsertClause({"1926.502", "1926.502", "Fall protection systems", ""});
    FindingRecord f;
    f.title = "Borde \xFF abierto";
    f.clause_ids = {"1926.501\xC3"};
    const Id id = s->addFinding(f);
    auto edited = *s->finding(id);
    edited.clause_ids = {"1926.502"};
    ASSERT_NO_THROW(s->updateFinding(edited, "ana"));
    ASSERT_NO_THROW(s->deleteFinding(id, "ana"));
    EXPECT_FALSE(s->finding(id).has_value());
    bool logged = false;
    for (const auto& e : s->auditLog())
        if (e.field == "deleted") logged = e.old_value.find("Borde \xEF\xBF\xBD abierto") != std::string::npos;
    EXPECT_TRUE(logged);
}
