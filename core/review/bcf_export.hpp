#pragma once
// The BCF 2.1 export (a .bcfzip): one topic per finding, with its snapshot (the best photo
// with the hazard's box) and a viewpoint from the camera that took it, for BIM coordination
// tools (BIMcollab, Procore, the Revit and Navisworks BCF plug-ins). How each field of a
// finding maps onto BCF: core/review/EXPORT_SCHEMA.md, section "BCF 2.1". Pure formatting
// over a snapshot (images are decoded and drawn with OpenCV), any thread.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "core/review/hazard_box.hpp"
#include "core/review/inspection_snapshot.hpp"
#include "core/review/report_exporters.hpp"

namespace sitewalk::core::review {

// The archive's bytes; empty when `progress` cancelled it.
std::string exportBcf(const InspectionSnapshot& s, const ProgressFn& progress = {});

// ---- the mappings, one place each (the export uses them; the tests check them) ----

// The topic GUID of a finding: the name-based UUID (version 5) of the inspection's uuid and
// the finding's id, so every export of the inspection gives a finding the same topic.
std::string bcfTopicGuid(const std::string& inspection_uuid, Id finding_id);
// TopicStatus: "Open" (open, confirmed) or "Closed" (resolved, false alarm).
const char* bcfTopicStatus(FindingStatus status);
// The label that keeps SiteWalk's own review state: "Awaiting review", "Confirmed",
// "Resolved", "False alarm".
const char* bcfReviewLabel(FindingStatus status);
// Priority from the severity: 1-2 "Low", 3 "Medium", 4 "High", 5 "Critical"; none outside 1..5.
std::optional<std::string> bcfPriority(int severity);
// xs:dateTime of a wall-clock stamp, in UTC: "2026-12-13T03:42:32Z".
std::string bcfDateTime(Timestamp t);
// A due date ("2026-12-31", a real calendar date) as xs:dateTime at noon UTC, the one time
// of day that is the same date from UTC-11 to UTC+11; nullopt for anything else.
std::optional<std::string> bcfDueDate(const std::string& iso_date);

// The camera of a viewpoint in the site (map) frame: z up, metres.
struct BcfCamera {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // unit, where the camera looks
    Eigen::Vector3d up = Eigen::Vector3d::UnitZ();         // unit, the image's up
    double field_of_view_deg = 60;                         // horizontal, within 45..60 as visinfo.xsd requires
};
// The frame's base pose composed with the camera's mount (the camera frame is x forward, z up).
BcfCamera bcfCamera(const CameraModel& camera, const Pose3& base_pose);

// The frame a finding's snapshot and viewpoint are taken from: of the frames with a photo,
// one whose box is drawn in red (unsafe) before amber (held) before none, then the highest
// severity, then the largest box, then the earliest. Null when no frame has a photo.
const FrameTrace* bcfBestFrame(const InspectionSnapshot& s, const FindingView& v);
// The photo as PNG with `box` drawn as the reports draw it (colour, label); empty when the
// bytes are not a JPEG that decodes, or one larger than the exports embed.
std::string bcfSnapshotPng(std::span<const std::uint8_t> jpeg, const std::optional<HazardBox>& box);

}  // namespace sitewalk::core::review
