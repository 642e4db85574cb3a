#pragma once
// Row readers shared by the store's translation units (private).
#include "core/store/records.hpp"
#include "core/store/sqlite_util.hpp"

namespace sitewalk::core::rows {

FrameRecord frame(const sql::Stmt& q);
// A pose as seven columns px, py, pz, qw, qx, qy, qz from `first` on (all null: no pose).
void bindPose(sql::Stmt& q, int first, const std::optional<Pose3>& pose);
Pose3 pose(const sql::Stmt& q, int first);

}  // namespace sitewalk::core::rows
