#pragma once
// Row readers shared by the store's translation units (private).
#include "core/store/records.hpp"
#include "core/store/sqlite_util.hpp"

namespace sitewalk::core::rows {

// A random (version 4) UUID: an inspection's, a webhook event's.
std::string newUuid();

FrameRecord frame(const sql::Stmt& q);
// A pose as seven columns px, py, pz, qw, qx, qy, qz from `first` on (all null: no pose).
void bindPose(sql::Stmt& q, int first, const std::optional<Pose3>& pose);
Pose3 pose(const sql::Stmt& q, int first);
// A hazard's place as eight columns kind, px, py, pz, bx, by, bz, uncertainty_m (kind ''
// or NULL: no place). A place whose numbers are not finite reads as none.
void bindPlace(sql::Stmt& q, int first, const std::optional<HazardPlace>& place);
std::optional<HazardPlace> place(const sql::Stmt& q, int first);
// An image box as four columns x0, y0, x1, y1 (all NULL: none); a stored box that is not a
// box inside the image reads as none.
void bindBox(sql::Stmt& q, int first, const std::optional<ImageBox>& box);
std::optional<ImageBox> box(const sql::Stmt& q, int first);

}  // namespace sitewalk::core::rows
