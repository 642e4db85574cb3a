#include "core/store/sqlite_util.hpp"

#include <filesystem>

namespace sitewalk::core::sql {

namespace {
// Which store a database is, for the messages: the helpers serve the inspections and the sites.
bool isSiteStore(sqlite3* db) {
    const char* file = db ? sqlite3_db_filename(db, "main") : nullptr;
    return file && std::filesystem::path(file).filename() == "sites.sqlite";
}
}  // namespace

void fail(sqlite3* db, int rc, const std::string& what) {
    const bool sites = isSiteStore(db);
    const std::string store = sites ? "The site store" : "The inspection";
    const int primary = rc & 0xff;
    const std::string detail = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    using K = StoreError::Kind;
    // A write refused for lack of space (or a file-size quota) surfaces as IOERR_WRITE: SQLite
    // reports SQLITE_FULL only for short writes, and its saved errno is not reliable here.
    const bool refused_write = rc == SQLITE_IOERR_WRITE || rc == SQLITE_IOERR_TRUNCATE || rc == SQLITE_IOERR_SHMSIZE;
    const int effective = refused_write ? SQLITE_FULL : primary;
    switch (effective) {
        case SQLITE_FULL:
            throw StoreError(K::DiskFull, "The disk is full (or refused the write) while " + what +
                                              ". Free some space and continue: everything saved so far is kept.");
        case SQLITE_READONLY:
        case SQLITE_PERM:
            throw StoreError(K::ReadOnly, store + " cannot be written while " + what +
                                              (sites ? " (read-only). Make the sites folder writable."
                                                     : " (read-only). Copy it to a writable folder or open it read-only."));
        case SQLITE_CORRUPT:
        case SQLITE_NOTADB:
            throw StoreError(K::Corrupt, store + " database is damaged (" + detail + ") while " +
                                             what + ". Restore it from a backup or export what can be read.");
        case SQLITE_BUSY:
        case SQLITE_LOCKED:
            throw StoreError(K::Busy, store + " is busy in another program while " + what +
                                          ". Close the other program and try again.");
        case SQLITE_IOERR:
        case SQLITE_CANTOPEN:
            throw StoreError(K::Io, std::string(sites ? "Could not read or write the site store while " : "Could not read or write the inspection while ") + what + ": " + detail);
        case SQLITE_CONSTRAINT:
            throw StoreError(K::Invalid, "Refused to store inconsistent data while " + what + ": " + detail);
        default:
            throw StoreError(K::Io, "Database error while " + what + ": " + detail);
    }
}

void exec(sqlite3* db, const char* sql) {
    char* err = nullptr;
    const int rc = sqlite3_exec(db, sql, nullptr, nullptr, &err);
    if (err) sqlite3_free(err);
    if (rc != SQLITE_OK) fail(db, rc, "updating the database");
}

Stmt::Stmt(sqlite3* db, std::string_view sql) : db_(db), sql_(sql) {
    const int rc = sqlite3_prepare_v2(db_, sql_.c_str(), static_cast<int>(sql_.size()), &stmt_, nullptr);
    if (rc != SQLITE_OK) fail(db_, rc, "preparing a query");
}

Stmt::~Stmt() { sqlite3_finalize(stmt_); }

Stmt& Stmt::bind(int i, std::int64_t v) {
    sqlite3_bind_int64(stmt_, i, v);
    return *this;
}
Stmt& Stmt::bind(int i, double v) {
    sqlite3_bind_double(stmt_, i, v);
    return *this;
}
Stmt& Stmt::bind(int i, const std::string& v) {
    sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
}
Stmt& Stmt::bindNull(int i) {
    sqlite3_bind_null(stmt_, i);
    return *this;
}

bool Stmt::step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    fail(db_, rc, "saving to the inspection");
}

void Stmt::run() {
    step();
    sqlite3_reset(stmt_);
}

void Stmt::reset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
}

std::int64_t Stmt::i64(int col) const { return sqlite3_column_int64(stmt_, col); }
double Stmt::f64(int col) const { return sqlite3_column_double(stmt_, col); }
std::string Stmt::text(int col) const {
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, col));
    return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col))) : std::string();
}
bool Stmt::isNull(int col) const { return sqlite3_column_type(stmt_, col) == SQLITE_NULL; }
std::optional<std::int64_t> Stmt::optI64(int col) const {
    if (isNull(col)) return std::nullopt;
    return i64(col);
}

void Stmt::unknownWord(const char* what, const std::string& word) const {
    const char* file = sqlite3_db_filename(db_, "main");
    const std::string where = file && *file ? " in " + std::filesystem::path(file).parent_path().string() : "";
    throw StoreError(StoreError::Kind::Corrupt, "The inspection" + where + " holds an unknown " + what + " ('" + word +
                                                    "'): the database was changed outside SiteWalk. Restore the "
                                                    "inspection from a backup or from its JSON export.");
}

}  // namespace sitewalk::core::sql
