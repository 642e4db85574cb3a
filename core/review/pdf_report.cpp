// The formal PDF inspection report: cover, summary and map, one section per finding,
// and appendices with the per-frame table and the edit history.
#include <algorithm>
#include <cmath>
#include <map>

#include "core/review/hazard_box.hpp"
#include "core/review/map_plan.hpp"
#include "core/review/pdf_layout.hpp"
#include "core/review/report_exporters.hpp"
#include "core/review/text_codec.hpp"

namespace sitewalk::core::review {
namespace {

struct Images {
    PdfWriter& writer;
    const InspectionSnapshot& snapshot;
    std::map<Id, int> handles;  // frame id -> image handle (-1: not a usable JPEG)

    int get(const FrameRecord& f) {
        auto it = handles.find(f.id);
        if (it != handles.end()) return it->second;
        const auto bytes = snapshot.readImage(f);
        auto info = readJpegInfo(bytes);
        // A reader would decode what the header claims, whatever the file holds.
        if (info && tooLargeToEmbed(*info)) {
            too_large[f.id] = pixelSize(*info);
            info.reset();
        }
        const int h = info ? writer.addJpeg(bytes, *info) : -1;
        if (info) sizes[h] = {info->width, info->height};
        handles.emplace(f.id, h);
        return h;
    }
    std::map<int, std::pair<int, int>> sizes;
    std::map<Id, std::string> too_large;  // frame id -> its claimed size, for the note
};

// B3's box over a photo drawn at (x, y) with size (w, h) points: a stroked rectangle in the
// photo's own place (the JPEG is embedded as it is) and a tag with the category above its
// top-left corner, or just inside it when the box touches the photo's top.
void drawHazardBox(PdfWriter& pdf, double x, double y, double w, double h, const HazardBox& hb) {
    const auto c = boxColour(hb.tone);
    const double bx = x + hb.box.x0 * w, by = y + (1 - hb.box.y1) * h;  // PDF's y goes up
    const double bw = hb.box.width() * w, bh = hb.box.height() * h;
    pdf.setStrokeColor(c.r / 255.0, c.g / 255.0, c.b / 255.0);
    pdf.setLineWidth(1.2);
    pdf.rect(bx, by, bw, bh, false, true);

    const double size = 5.5, pad = 1.5, tag_h = size + 2 * pad;
    const std::string label = elide(toWinAnsi(boxLabel(hb)), PdfFont::HelveticaBold, size, w - 2 * pad);
    const double tag_w = textWidth(label, PdfFont::HelveticaBold, size) + 2 * pad;
    const double tag_x = std::max(x, std::min(bx, x + w - tag_w));
    const double top = by + bh;
    const double tag_y = top + tag_h <= y + h ? top - 0.6 : top - tag_h;  // on the line, or inside
    pdf.setFillColor(c.r / 255.0, c.g / 255.0, c.b / 255.0);
    pdf.rect(tag_x, tag_y, tag_w, tag_h, true, false);
    const auto t = boxTextColour(hb.tone);
    pdf.setFillColor(t.r / 255.0, t.g / 255.0, t.b / 255.0);
    pdf.text(tag_x + pad, tag_y + pad + 0.8, PdfFont::HelveticaBold, size, label);
    pdf.setFillColor(0, 0, 0);
}

// The plan of the walk in `box`: grid, trajectory, start, and the findings' markers.
// `only` > 0 draws that finding's frames large and the others faint.
void drawMap(PdfWriter& w, const MapPlan& plan, const PlanBox& box, const std::vector<FindingView>& views, int only) {
    w.setFillColor(0.98, 0.98, 0.98);
    w.setStrokeColor(0.6, 0.6, 0.6);
    w.setLineWidth(0.5);
    w.rect(box.x, box.y, box.width, box.height, true, true);
    if (plan.empty()) {
        w.setFillColor(0.4, 0.4, 0.4);
        w.text(box.x + 6, box.y + box.height / 2, PdfFont::Helvetica, 8, "No poses recorded");
        w.setFillColor(0, 0, 0);
        return;
    }
    const PlanBox inner{box.x + 6, box.y + 6, box.width - 12, box.height - 12, false};
    const double step = plan.gridStep();
    w.setStrokeColor(0.88, 0.88, 0.88);
    w.setLineWidth(0.3);
    for (double x : plan.gridLines(true)) {
        const auto a = plan.toBox({x, plan.minCorner().y}, inner), b = plan.toBox({x, plan.maxCorner().y}, inner);
        w.line(a.x, a.y, b.x, b.y);
    }
    for (double y : plan.gridLines(false)) {
        const auto a = plan.toBox({plan.minCorner().x, y}, inner), b = plan.toBox({plan.maxCorner().x, y}, inner);
        w.line(a.x, a.y, b.x, b.y);
    }
    std::vector<double> xy;
    for (const auto& p : plan.trajectory()) {
        const auto q = plan.toBox(p, inner);
        xy.push_back(q.x);
        xy.push_back(q.y);
    }
    w.setStrokeColor(0.08, 0.4, 0.75);
    w.setLineWidth(only > 0 ? 0.8 : 1.4);
    w.polyline(xy);
    const auto start = plan.toBox(plan.trajectory().front(), inner);
    w.setFillColor(0.18, 0.49, 0.2);
    w.circle(start.x, start.y, only > 0 ? 2.5 : 3.5, true, false);
    for (const auto& v : views) {
        if (v.finding->status == FindingStatus::FalseAlarm && v.number != only) continue;
        if (only > 0 && v.number != only) continue;
        bool first = true;
        for (const auto* t : v.frames) {
            const auto p = plan.framePosition(t->frame.id);
            if (!p) continue;
            const auto q = plan.toBox(*p, inner);
            w.setFillColor(0.78, 0.16, 0.16);
            const double r = only > 0 ? 3.0 : (first ? 6.5 : 2.0);
            w.circle(q.x, q.y, r, true, false);
            if (first && only == 0) {
                const std::string n = std::to_string(v.number);
                w.setFillColor(1, 1, 1);
                w.text(q.x - textWidth(n, PdfFont::HelveticaBold, 7) / 2, q.y - 2.5, PdfFont::HelveticaBold, 7, n);
            }
            first = false;
        }
    }
    w.setFillColor(0.35, 0.35, 0.35);
    w.text(box.x + 4, box.y + 3, PdfFont::Helvetica, 6.5, "grid " + fixed(step, step < 1 ? 1 : 0) + " m");
    w.setFillColor(0, 0, 0);
}

void cover(PdfLayout& L, const InspectionSnapshot& s) {
    L.newPage();
    auto& w = L.writer();
    w.setFillColor(0.1, 0.1, 0.1);
    w.text(PdfLayout::kLeft, 700, PdfFont::HelveticaBold, 24, "Construction Site Safety Inspection");
    w.text(PdfLayout::kLeft, 676, PdfFont::Helvetica, 13, "Inspection report (29 CFR 1926)");
    w.setStrokeColor(0.8, 0.1, 0.1);
    w.setLineWidth(2);
    w.line(PdfLayout::kLeft, 664, PdfLayout::kRight, 664);
    L.setY(640);
    const auto sum = summarize(s.findings);
    L.field("Site", s.info.site, 11);
    L.field("Date", isoTime(s.info.started_at), 11);
    L.field("Robot", s.info.robot, 11);
    L.field("Inspector", s.info.inspector, 11);
    L.field("Source", std::string(toString(s.info.source_kind)) + ": " + s.info.source, 11);
    L.field("Inspection id", s.info.uuid, 11);
    L.field("Frames", std::to_string(s.frames.size()), 11);
    L.field("Findings", std::to_string(s.findings.size()) + " (" + std::to_string(sum.false_alarms) +
                            " marked false alarm by the inspector)", 11);
    L.gap(30);
    L.paragraph("The findings in this report were drafted by a chain of AI models (caption, regulation "
                "retrieval and rules, per-frame assessment, report) and reviewed by the inspector, who "
                "confirmed, edited or rejected each one. Each finding names the frames it rests on and "
                "the trace labels (e.g. B16-3AB) that lead back to the evidence.", PdfFont::Helvetica, 10);
    w.setLineWidth(0.6);
    w.setStrokeColor(0, 0, 0);
    w.line(PdfLayout::kLeft, 150, 300, 150);
    w.line(340, 150, PdfLayout::kRight, 150);
    w.text(PdfLayout::kLeft, 138, PdfFont::Helvetica, 9, "Inspector signature");
    w.text(340, 138, PdfFont::Helvetica, 9, "Date");
}

void summary(PdfLayout& L, const InspectionSnapshot& s, const std::vector<FindingView>& views) {
    L.newPage();
    L.heading("1. Summary by category and severity", 14);
    const auto sum = summarize(s.findings);
    std::vector<PdfLayout::Column> cols{{"Category", 145}};
    for (int sev = 1; sev <= 5; ++sev) cols.push_back({"Severity " + std::to_string(sev), 60});
    cols.push_back({"Total", 50});
    std::vector<std::vector<std::string>> rows;
    int grand = 0;
    for (const auto& [cat, counts] : sum.by_category) {
        std::vector<std::string> r{categoryText(cat)};
        int total = counts[0];
        for (std::size_t sev = 1; sev <= 5; ++sev) {
            r.push_back(std::to_string(counts[sev]));
            total += counts[sev];
        }
        r.push_back(std::to_string(total));
        grand += total;
        rows.push_back(std::move(r));
    }
    rows.push_back({"All categories", "", "", "", "", "", std::to_string(grand)});
    L.table(cols, rows, 9);
    L.paragraph(std::to_string(sum.false_alarms) + " findings marked false alarm are left out of the table.");
    L.gap(10);
    L.heading("2. Map of the walk", 14);
    std::vector<FrameRecord> frames;
    for (const auto& t : s.frames) frames.push_back(t.frame);
    const MapPlan plan(frames);
    const double h = 330;
    L.need(h + 20);
    drawMap(L.writer(), plan, {PdfLayout::kLeft, L.y() - h, PdfLayout::kWidth, h, false}, views, 0);
    L.setY(L.y() - h - 4);
    L.paragraph("Blue: the robot's path from the green start. Red: where each finding was first seen, "
                "numbered as in section 3. Positions are the robot's pose in the map frame when the frame was taken." +
                    (plan.leftOff() ? " " + plan.leftOffNote() : std::string()),
                PdfFont::Helvetica, 8);
}

void finding(PdfLayout& L, Images& images, const InspectionSnapshot& s, const MapPlan& plan,
             const std::vector<FindingView>& views, const FindingView& v) {
    const auto& f = *v.finding;
    L.gap(8);
    L.heading(findingLabel(v.number) + "  " + f.title, 12);
    std::string meta = "Status: " + statusText(f.status) + "  |  Severity: " + std::to_string(f.severity) +
                       "  |  Category: " + categoryText(f.category);
    if (!timeSpan(s, v).empty()) meta += "  |  Seen: " + timeSpan(s, v);
    if (f.origin == FindingOrigin::Human) meta += "  |  Added by the inspector";
    L.paragraph(meta, PdfFont::HelveticaBold, 8.5);
    L.paragraph(f.text);

    // Up to three thumbnails and this finding's place on the map, side by side.
    if (!v.frames.empty() || !plan.empty()) {
        const double th = 96, tw = 128, cap = 20;
        L.need(th + cap + 6);
        const double top = L.y() - 4;
        double x = PdfLayout::kLeft;
        auto& w = L.writer();
        const std::size_t shown = std::min<std::size_t>(v.frames.size(), 3);
        bool unsafe = false, held = false;
        for (std::size_t i = 0; i < shown; ++i) {
            const auto* t = v.frames[i];
            const int h = images.get(t->frame);
            if (h >= 0) {
                const auto [iw, ih] = images.sizes[h];
                const double scale = std::min(tw / iw, th / ih);
                const double dw = iw * scale, dh = ih * scale;
                const double ix = x + (tw - dw) / 2, iy = top - th + (th - dh) / 2;
                w.image(h, ix, iy, dw, dh);
                if (const auto hb = hazardBox(*t)) {
                    drawHazardBox(w, ix, iy, dw, dh, *hb);
                    (hb->tone == BoxTone::Held ? held : unsafe) = true;
                }
            } else {
                w.setFillColor(0.9, 0.9, 0.9);
                w.rect(x, top - th, tw, th, true, false);
                w.setFillColor(0.4, 0.4, 0.4);
                if (const auto big = images.too_large.find(t->frame.id); big != images.too_large.end()) {
                    w.text(x + 8, top - th / 2 + 5, PdfFont::Helvetica, 7.5, "image too large to show:");
                    w.text(x + 8, top - th / 2 - 5, PdfFont::Helvetica, 7.5, big->second);
                } else {
                    w.text(x + 8, top - th / 2, PdfFont::Helvetica, 7.5, "image unavailable");
                }
            }
            w.setFillColor(0, 0, 0);
            w.text(x, top - th - 9, PdfFont::Helvetica, 7,
                   toWinAnsi("Frame " + std::to_string(t->frame.index) + ", t = " + offsetText(frameOffset(s, t->frame))));
            w.text(x, top - th - 17, PdfFont::Helvetica, 7,
                   toWinAnsi(traceLabel(*t, 1) + "  " + traceLabel(*t, 2) + "  " + traceLabel(*t, 3)));
            x += tw + 8;
        }
        if (v.frames.size() > shown) {
            w.text(x - 6, top - th - 9, PdfFont::Helvetica, 7, "+" + std::to_string(v.frames.size() - shown) + " more");
        }
        const double mw = PdfLayout::kRight - std::max(x, PdfLayout::kLeft + 3 * (tw + 8)) ;
        if (mw > 60) drawMap(w, plan, {PdfLayout::kRight - mw, top - th, mw, th, false}, views, v.number);
        L.setY(top - th - cap - 4);
        if (unsafe || held) L.paragraph(boxLegend(unsafe, held), PdfFont::Helvetica, 7);
    }

    if (!v.clauses.empty() || !v.missing_clauses.empty()) {
        L.paragraph("OSHA citations", PdfFont::HelveticaBold, 9.5);
        for (const auto* c : v.clauses) {
            L.paragraph("29 CFR " + c->clause_id + (c->title.empty() ? "" : "  " + c->title), PdfFont::HelveticaBold, 8.5, 8);
            L.paragraph(c->text, PdfFont::Helvetica, 8, 16);
        }
        for (const auto& c : v.missing_clauses)
            L.paragraph("29 CFR " + c + "  (clause text not in this inspection)", PdfFont::HelveticaBold, 8.5, 8);
    }
    if (!v.frames.empty()) {
        L.paragraph("Reasoning trace", PdfFont::HelveticaBold, 9.5);
        std::vector<std::vector<std::string>> rows;
        for (const auto* t : v.frames) {
            const std::string verdict =
                t->assessment ? (t->assessment->status == AssessmentStatus::Failed
                                     ? std::string("failed")
                                     : std::string(toString(t->assessment->label)) + ", severity " +
                                           std::to_string(t->assessment->severity))
                              : "-";
            rows.push_back({traceLabel(*t, 3), offsetText(frameOffset(s, t->frame)), verdict,
                            t->assessment ? t->assessment->reason : "",
                            t->override_ ? std::string(toString(t->override_->label)) + ": " + t->override_->reason : ""});
        }
        L.table({{"Label", 55}, {"Time", 45}, {"Model verdict", 75}, {"Reason", 210}, {"Inspector", 110}}, rows, 7.5, 4);
    }
    L.field("Corrective action", f.corrective_action);
    L.field("Responsible", f.responsible);
    L.field("Due", f.due_date);
    L.gap(4);
    L.writer().setStrokeColor(0.75, 0.75, 0.75);
    L.writer().setLineWidth(0.5);
    L.need(4);
    L.writer().line(PdfLayout::kLeft, L.y(), PdfLayout::kRight, L.y());
}

}  // namespace

std::string exportPdf(const InspectionSnapshot& s, const ProgressFn& progress) {
    PdfWriter w;
    PdfLayout L(w, "Safety inspection - " + s.info.site + " - " + isoDate(s.info.started_at));
    Images images{w, s, {}, {}, {}};
    const auto views = findingViews(s);
    std::vector<FrameRecord> frames;
    for (const auto& t : s.frames) frames.push_back(t.frame);
    const MapPlan plan(frames);
    const int total = static_cast<int>(views.size()) + 2;
    int done = 0;

    cover(L, s);
    summary(L, s, views);
    if (progress && !progress(++done, total)) return {};

    L.newPage();
    L.heading("3. Findings", 14);
    if (views.empty()) L.paragraph("No findings.");
    for (const auto& v : views) {
        finding(L, images, s, plan, views, v);
        if (progress && !progress(++done, total)) return {};
    }

    L.newPage();
    L.heading("Appendix A. Frames", 14);
    std::vector<std::vector<std::string>> rows;
    for (const auto& t : s.frames) {
        const std::string pos = t.frame.pose ? fixed(t.frame.pose->translation().x(), 1) + ", " +
                                                   fixed(t.frame.pose->translation().y(), 1)
                                             : "-";
        const std::string model = modelText(t);
        rows.push_back({std::to_string(t.frame.index), offsetText(frameOffset(s, t.frame)), pos, model,
                        t.override_ ? toString(t.override_->label) : "", toString(effectiveLabel(t)), traceLabel(t, 3),
                        t.caption ? t.caption->text : ""});
    }
    L.table({{"Frame", 32}, {"Time", 42}, {"x, y (m)", 50}, {"Model", 55}, {"Override", 45}, {"Verdict", 40},
             {"Trace", 50}, {"Caption", 181}}, rows, 7, 3);

    L.gap(10);
    L.heading("Appendix B. Edit history", 14);
    if (s.audit.empty()) {
        L.paragraph("No edits.");
    } else {
        std::vector<std::vector<std::string>> edits;
        for (const auto& e : s.audit)
            edits.push_back({isoTime(e.at), e.who, auditSubject(s, views, e), e.field, e.old_value, e.new_value});
        L.table({{"When", 80}, {"Who", 60}, {"What", 55}, {"Field", 70}, {"Old", 115}, {"New", 115}}, edits, 7, 3);
    }
    if (progress) progress(total, total);

    PdfMetadata meta;
    meta.title = "Safety inspection " + s.info.site + " " + isoDate(s.info.started_at);
    meta.author = s.info.inspector;
    meta.subject = "Construction site safety inspection (29 CFR 1926)";
    meta.creator = "SiteWalk";
    std::string d = isoTime(s.info.started_at);  // D:YYYYMMDDHHmmSSZ, deterministic per inspection
    d.erase(std::remove_if(d.begin(), d.end(), [](char c) { return c == '-' || c == ':' || c == 'T'; }), d.end());
    meta.creation_date = "D:" + d;
    return w.finish(meta);
}

}  // namespace sitewalk::core::review
