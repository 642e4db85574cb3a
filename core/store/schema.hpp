#pragma once
// The inspection database schema as an ordered list of forward migrations.
// Migration i (1-based) takes a database from version i-1 to version i.
#include <sqlite3.h>

#include <span>

namespace sitewalk::core::schema {

// 'SWLK': marks a SQLite file as a SiteWalk inspection.
inline constexpr int kApplicationId = 0x53574C4B;

std::span<const char* const> migrations();
int latestVersion();
// The oldest version that opens read-only without an upgrade: later versions added tables,
// which read as empty, and moved the simulator's truth out of `frames` (version 5), which is
// read from the old columns (InspectionStore checks schemaVersion() before using either).
int oldestReadOnlyVersion();
// Applies migrations from the database's version up to `target` in one transaction.
void migrate(sqlite3* db, int target);

}  // namespace sitewalk::core::schema
