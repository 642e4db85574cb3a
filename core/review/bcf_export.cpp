#include "core/review/bcf_export.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <tuple>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/review/jpeg_info.hpp"
#include "core/review/name_uuid.hpp"
#include "core/review/record_json.hpp"
#include "core/review/report_text.hpp"
#include "core/review/text_codec.hpp"
#include "core/review/xml_writer.hpp"
#include "core/review/zip_writer.hpp"

namespace sitewalk::core::review {

namespace {

// Every GUID of an inspection's export is named under this URN, so that no two inspections
// share one and the same inspection always gives the same ones.
std::string inspectionUrn(const std::string& uuid) {
    std::string id = uuid;
    std::transform(id.begin(), id.end(), id.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return "urn:sitewalk:inspection:" + id;
}

std::string findingUrn(const std::string& inspection_urn, Id finding_id) {
    return inspection_urn + ":finding:" + std::to_string(finding_id);
}

std::string guidOf(const std::string& name) { return uuidV5(kUrlNamespace, name); }

std::string number(double v) {
    if (!std::isfinite(v)) return "0";
    std::string t = fixed(v, 6);
    if (t == "-0.000000") t = "0.000000";
    return t;
}

// The assessment's box area, for choosing the best frame (0 without a box).
double boxArea(const FrameTrace& t) {
    const auto hb = hazardBox(t);
    return hb ? hb->box.width() * hb->box.height() : 0.0;
}

// The audit entries about one finding, in log order.
std::vector<const AuditEntry*> auditOf(const InspectionSnapshot& s, Id finding_id) {
    std::vector<const AuditEntry*> out;
    for (const auto& e : s.audit)
        if (e.entity == AuditEntity::Finding && e.entity_id == finding_id) out.push_back(&e);
    return out;
}

bool isCreation(const AuditEntry& e) { return e.field == "created" || e.field == "restored"; }

std::string statusWords(const std::string& word) {
    const auto st = fromString<FindingStatus>(word);
    return st ? statusText(*st) : word;
}

struct Snapshot {
    std::string png;
    std::optional<BcfCamera> camera;
    std::string viewpoint_guid;
};

void point(XmlWriter& x, const char* name, const Eigen::Vector3d& v) {
    x.start(name);
    x.element("X", number(v.x()));
    x.element("Y", number(v.y()));
    x.element("Z", number(v.z()));
    x.end();
}

std::string viewpointXml(const std::string& guid, const BcfCamera& c) {
    XmlWriter x;
    x.start("VisualizationInfo", {{"Guid", guid}});
    x.start("PerspectiveCamera");
    point(x, "CameraViewPoint", c.position);
    point(x, "CameraDirection", c.direction);
    point(x, "CameraUpVector", c.up);
    x.element("FieldOfView", number(c.field_of_view_deg));
    x.end();
    x.end();
    return x.finish();
}

std::string versionXml() {
    XmlWriter x;
    x.start("Version", {{"VersionId", "2.1"},
                        {"xsi:noNamespaceSchemaLocation", "version.xsd"},
                        {"xmlns:xsi", "http://www.w3.org/2001/XMLSchema-instance"}});
    x.element("DetailedVersion", "2.1");
    x.end();
    return x.finish();
}

struct Comment {
    std::string guid;
    Timestamp date;
    std::string author;
    std::string text;
    std::optional<Timestamp> modified;
    std::string modified_author;
};

std::string authorOr(const std::string& who, const std::string& fallback) {
    return who.empty() ? fallback : who;
}

std::string description(const InspectionSnapshot& s, const FindingView& v) {
    const auto& f = *v.finding;
    std::string d = f.text;
    const auto para = [&](const std::string& text) {
        if (text.empty()) return;
        if (!d.empty()) d += "\n\n";
        d += text;
    };
    if (!f.corrective_action.empty()) para("Corrective action: " + f.corrective_action);
    if (f.place) para("Where: " + describePlace(*f.place) + ".");
    if (!v.frames.empty()) {
        std::string frames;
        for (const auto* t : v.frames) frames += (frames.empty() ? "" : ", ") + std::to_string(t->frame.index);
        para(std::string(v.frames.size() == 1 ? "Seen in frame " : "Seen in frames ") + frames + " (" + timeSpan(s, v) +
             " into the walk).");
    }
    std::string cites;
    for (const auto* c : v.clauses)
        cites += (cites.empty() ? "" : "; ") + citationLabel(c->clause_id) + (c->title.empty() ? "" : " " + c->title);
    for (const auto& c : v.missing_clauses) cites += (cites.empty() ? "" : "; ") + citationLabel(c);
    if (!cites.empty()) para("Citations: " + cites + (cites.back() == '.' ? "" : "."));
    if (!f.due_date.empty() && !bcfDueDate(f.due_date)) para("Due: " + f.due_date);
    para("Severity " + std::to_string(f.severity) + " of 5. From the SiteWalk inspection of " + s.info.site + " on " +
         isoDate(s.info.started_at) + (s.info.inspector.empty() ? "" : " by " + s.info.inspector) + ".");
    return d;
}

std::string markupXml(const InspectionSnapshot& s, const FindingView& v, const std::string& topic_guid,
                      const std::string& urn, const std::optional<std::string>& viewpoint_guid, bool has_viewpoint_file,
                      bool has_snapshot) {
    const auto& f = *v.finding;
    const std::string default_author = s.info.inspector.empty() ? std::string("SiteWalk") : s.info.inspector;
    const auto audit = auditOf(s, f.id);

    // Created: when a person added it (the audit log says), else with the report that wrote it.
    Timestamp created = s.info.ended_at.value_or(s.info.started_at);
    if (s.report && f.report_id && *f.report_id == s.report->id) created = s.report->created_at;
    std::string creator = default_author;
    for (const auto* e : audit)
        if (isCreation(*e)) {
            created = e->at;
            creator = authorOr(e->who, default_author);
            break;
        }
    const AuditEntry* modified = nullptr;
    for (const auto* e : audit)
        if (!isCreation(*e)) modified = e;

    XmlWriter x;
    x.start("Markup");
    x.start("Topic", {{"Guid", topic_guid}, {"TopicType", "Issue"}, {"TopicStatus", bcfTopicStatus(f.status)}});
    x.element("Title", f.title.empty() ? "Finding " + findingLabel(v.number) : f.title);
    if (const auto p = bcfPriority(f.severity)) x.element("Priority", *p);
    x.element("Index", std::to_string(v.number));
    x.element("Labels", categoryText(f.category));
    for (const auto& c : f.clause_ids)
        if (!c.empty()) x.element("Labels", citationLabel(c));
    x.element("Labels", bcfReviewLabel(f.status));
    x.element("CreationDate", bcfDateTime(created));
    x.element("CreationAuthor", creator);
    if (modified) {
        x.element("ModifiedDate", bcfDateTime(modified->at));
        x.element("ModifiedAuthor", authorOr(modified->who, default_author));
    }
    if (const auto due = bcfDueDate(f.due_date)) x.element("DueDate", *due);
    if (!f.responsible.empty()) x.element("AssignedTo", f.responsible);
    x.element("Description", description(s, v));
    x.end();  // Topic

    std::vector<Comment> comments;
    if (!f.notes.empty()) {
        Comment c{guidOf(urn + ":notes"), created, creator, f.notes, std::nullopt, {}};
        std::vector<const AuditEntry*> edits;
        for (const auto* e : audit)
            if (e->field == "notes") edits.push_back(e);
        if (!edits.empty()) {
            c.date = edits.front()->at;
            c.author = authorOr(edits.front()->who, default_author);
            if (edits.size() > 1) {
                c.modified = edits.back()->at;
                c.modified_author = authorOr(edits.back()->who, default_author);
            }
        }
        comments.push_back(std::move(c));
    }
    for (const auto* e : audit) {
        if (e->field != "status") continue;
        comments.push_back({guidOf(urn + ":audit:" + std::to_string(e->id)), e->at, authorOr(e->who, default_author),
                            "Status changed from " + statusWords(e->old_value) + " to " + statusWords(e->new_value) + ".",
                            std::nullopt, {}});
    }
    std::stable_sort(comments.begin(), comments.end(), [](const Comment& a, const Comment& b) { return a.date < b.date; });
    for (const auto& c : comments) {
        x.start("Comment", {{"Guid", c.guid}});
        x.element("Date", bcfDateTime(c.date));
        x.element("Author", c.author);
        x.element("Comment", c.text);
        if (viewpoint_guid) x.empty("Viewpoint", {{"Guid", *viewpoint_guid}});
        if (c.modified) {
            x.element("ModifiedDate", bcfDateTime(*c.modified));
            x.element("ModifiedAuthor", c.modified_author);
        }
        x.end();
    }
    if (viewpoint_guid) {
        x.start("Viewpoints", {{"Guid", *viewpoint_guid}});
        if (has_viewpoint_file) x.element("Viewpoint", "viewpoint.bcfv");
        if (has_snapshot) x.element("Snapshot", "snapshot.png");
        x.end();
    }
    x.end();  // Markup
    return x.finish();
}

// When the archive's entries say they were written: the inspection's last change, so the
// same inspection gives the same bytes.
Timestamp lastChange(const InspectionSnapshot& s) {
    Timestamp t = s.info.ended_at.value_or(s.info.started_at);
    if (s.report) t = std::max(t, s.report->created_at);
    for (const auto& e : s.audit) t = std::max(t, e.at);
    return t;
}

}  // namespace

std::string bcfTopicGuid(const std::string& inspection_uuid, Id finding_id) {
    return guidOf(findingUrn(inspectionUrn(inspection_uuid), finding_id));
}

const char* bcfTopicStatus(FindingStatus status) {
    switch (status) {
        case FindingStatus::Open:
        case FindingStatus::Confirmed: return "Open";
        case FindingStatus::Resolved:
        case FindingStatus::FalseAlarm: return "Closed";
    }
    return "Open";
}

const char* bcfReviewLabel(FindingStatus status) {
    switch (status) {
        case FindingStatus::Open: return "Awaiting review";
        case FindingStatus::Confirmed: return "Confirmed";
        case FindingStatus::Resolved: return "Resolved";
        case FindingStatus::FalseAlarm: return "False alarm";
    }
    return "Awaiting review";
}

std::optional<std::string> bcfPriority(int severity) {
    switch (severity) {
        case 1:
        case 2: return "Low";
        case 3: return "Medium";
        case 4: return "High";
        case 5: return "Critical";
        default: return std::nullopt;
    }
}

std::string bcfDateTime(Timestamp t) { return isoTime(t); }

std::optional<std::string> bcfDueDate(const std::string& d) {
    if (d.size() != 10 || d[4] != '-' || d[7] != '-') return std::nullopt;
    for (int i : {0, 1, 2, 3, 5, 6, 8, 9})
        if (!std::isdigit(static_cast<unsigned char>(d[static_cast<std::size_t>(i)]))) return std::nullopt;
    const int year = std::stoi(d.substr(0, 4)), month = std::stoi(d.substr(5, 2)), day = std::stoi(d.substr(8, 2));
    static constexpr int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    if (year < 1 || month < 1 || month > 12 || day < 1) return std::nullopt;
    const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
    if (day > kDays[month - 1] + (month == 2 && leap ? 1 : 0)) return std::nullopt;
    return d + "T12:00:00Z";
}

BcfCamera bcfCamera(const CameraModel& camera, const Pose3& base_pose) {
    const Pose3 world_T_camera = base_pose * camera.base_T_camera;
    BcfCamera c;
    c.position = world_T_camera.translation();
    c.direction = world_T_camera.linear().col(0).normalized();
    c.up = world_T_camera.linear().col(2).normalized();
    // visinfo.xsd allows 45..60 degrees; a wider camera (the Go2's is 100) is shown narrower,
    // around the same direction: the BIM view is the middle of the photo.
    c.field_of_view_deg = std::clamp(camera.hfov_deg, 45.0, 60.0);
    return c;
}

const FrameTrace* bcfBestFrame(const InspectionSnapshot& s, const FindingView& v) {
    const FrameTrace* best = nullptr;
    const auto rank = [](const FrameTrace& t) {
        const auto hb = hazardBox(t);
        const int tone = !hb ? 0 : hb->tone == BoxTone::Unsafe ? 2 : 1;
        const int severity = t.assessment ? t.assessment->severity : 0;
        return std::tuple(tone, severity, boxArea(t));
    };
    for (const auto* t : v.frames) {  // capture order: a tie keeps the earliest
        if (s.readImage(t->frame).empty()) continue;
        if (!best || rank(*t) > rank(*best)) best = t;
    }
    return best;
}

std::string bcfSnapshotPng(std::span<const std::uint8_t> jpeg, const std::optional<HazardBox>& box) {
    const auto info = readJpegInfo(jpeg);
    if (!info || tooLargeToEmbed(*info)) return {};
    cv::Mat img;
    try {
        const cv::Mat raw(1, static_cast<int>(jpeg.size()), CV_8U, const_cast<std::uint8_t*>(jpeg.data()));
        img = cv::imdecode(raw, cv::IMREAD_COLOR);
        if (img.empty()) return {};
        // BIM tools show snapshots in a panel; a photo larger than 2048 pixels only costs space.
        const int longest = std::max(img.cols, img.rows);
        if (longest > 2048) {
            const double k = 2048.0 / longest;
            cv::resize(img, img, cv::Size(), k, k, cv::INTER_AREA);
        }
        if (box) {
            const BoxColour c = boxColour(box->tone), tc = boxTextColour(box->tone);
            const cv::Scalar colour(c.b, c.g, c.r), text_colour(tc.b, tc.g, tc.r);
            const int w = img.cols, h = img.rows;
            const int thick = std::max(2, static_cast<int>(std::lround(std::min(w, h) / 180.0)));
            const cv::Point p0(static_cast<int>(std::lround(box->box.x0 * w)), static_cast<int>(std::lround(box->box.y0 * h)));
            const cv::Point p1(std::max(p0.x, static_cast<int>(std::lround(box->box.x1 * w)) - 1),
                               std::max(p0.y, static_cast<int>(std::lround(box->box.y1 * h)) - 1));
            // Drawn inwards from the box's edges, so the line is inside the box as in the PDF.
            for (int i = 0; i < thick; ++i)
                cv::rectangle(img, p0 + cv::Point(i, i), p1 - cv::Point(i, i), colour, 1, cv::LINE_8);
            // The label above the box (inside it when the box touches the top), in ASCII as
            // OpenCV's font has no other letters.
            std::string label = boxLabel(*box);
            for (char& ch : label)
                if (static_cast<unsigned char>(ch) >= 0x80 || static_cast<unsigned char>(ch) < 0x20) ch = '?';
            const double scale = std::max(0.4, h / 1200.0);
            const int font_thick = std::max(1, static_cast<int>(std::lround(scale * 1.5)));
            int baseline = 0;
            const cv::Size ts = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, scale, font_thick, &baseline);
            const int pad = std::max(2, ts.height / 4);
            const int tag_h = ts.height + baseline + 2 * pad;
            const int top = p0.y - tag_h >= 0 ? p0.y - tag_h : p0.y;
            const int left = std::min(p0.x, std::max(0, w - ts.width - 2 * pad));
            cv::rectangle(img, cv::Rect(left, top, std::min(ts.width + 2 * pad, w - left), std::min(tag_h, h - top)), colour,
                          cv::FILLED);
            cv::putText(img, label, cv::Point(left + pad, top + pad + ts.height), cv::FONT_HERSHEY_SIMPLEX, scale,
                        text_colour, font_thick, cv::LINE_AA);
        }
        std::vector<std::uint8_t> png;
        if (!cv::imencode(".png", img, png, {cv::IMWRITE_PNG_COMPRESSION, 6})) return {};
        return {png.begin(), png.end()};
    } catch (const cv::Exception&) {
        return {};  // a JPEG OpenCV cannot decode: the topic goes without a snapshot
    }
}

std::string exportBcf(const InspectionSnapshot& s, const ProgressFn& progress) {
    const auto views = findingViews(s);
    const std::string urn = inspectionUrn(s.info.uuid);
    const auto camera = cameraFromSettings(s.info.settings_json);
    ZipWriter zip(lastChange(s));
    zip.addFile("bcf.version", versionXml());
    int done = 0;
    for (const auto& v : views) {
        const auto& f = *v.finding;
        const std::string furn = findingUrn(urn, f.id);
        const std::string topic = guidOf(furn);
        std::string png;
        std::optional<BcfCamera> cam;
        std::optional<std::string> viewpoint_guid;
        if (const auto* best = bcfBestFrame(s, v)) {
            png = bcfSnapshotPng(s.readImage(best->frame), hazardBox(*best));
            if (camera && best->frame.pose) cam = bcfCamera(*camera, *best->frame.pose);
            if (!png.empty() || cam) {
                // A viewpoint never changes once made (BCF 2.1): its GUID is named by what it
                // shows, so a re-export with another photo or box adds a viewpoint.
                std::string content = std::to_string(best->frame.id) + ":" + png;
                if (cam) content += ":" + viewpointXml("", *cam);
                viewpoint_guid = guidOf(furn + ":viewpoint:" + hexText(sha1(content)));
            }
        }
        zip.addFolder(topic);
        zip.addFile(topic + "/markup.bcf", markupXml(s, v, topic, furn, viewpoint_guid, cam.has_value(), !png.empty()));
        if (cam) zip.addFile(topic + "/viewpoint.bcfv", viewpointXml(*viewpoint_guid, *cam));
        if (!png.empty()) zip.addFile(topic + "/snapshot.png", png, false);
        if (progress && !progress(++done, static_cast<int>(views.size()))) return {};
    }
    return zip.finish();
}

}  // namespace sitewalk::core::review
