#pragma once
// Row readers shared by the store's translation units (private).
#include "core/store/records.hpp"
#include "core/store/sqlite_util.hpp"

namespace sitewalk::core::rows {

FrameRecord frame(const sql::Stmt& q);

}  // namespace sitewalk::core::rows
