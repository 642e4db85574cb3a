#pragma once
// Thin RAII helpers over the SQLite C API, private to the store.
#include <sqlite3.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/store/store_error.hpp"

namespace sitewalk::core::sql {

// Turns a SQLite result code into a StoreError a user can act on.
[[noreturn]] void fail(sqlite3* db, int rc, const std::string& what);
void exec(sqlite3* db, const char* sql);

class Stmt {
public:
    Stmt(sqlite3* db, std::string_view sql);
    ~Stmt();
    Stmt(const Stmt&) = delete;
    Stmt& operator=(const Stmt&) = delete;

    Stmt& bind(int i, std::int64_t v);
    Stmt& bind(int i, int v) { return bind(i, static_cast<std::int64_t>(v)); }
    Stmt& bind(int i, double v);
    Stmt& bind(int i, const std::string& v);
    Stmt& bind(int i, const char* v) { return bind(i, std::string(v)); }
    Stmt& bindNull(int i);
    template <class T>
    Stmt& bind(int i, const std::optional<T>& v) {
        return v ? bind(i, *v) : bindNull(i);
    }

    bool step();            // true while a row is available
    void run();             // steps once, expecting no row
    void reset();

    std::int64_t i64(int col) const;
    double f64(int col) const;
    std::string text(int col) const;
    bool isNull(int col) const;
    std::optional<std::int64_t> optI64(int col) const;

private:
    sqlite3* db_;
    sqlite3_stmt* stmt_ = nullptr;
    std::string sql_;
};

}  // namespace sitewalk::core::sql
