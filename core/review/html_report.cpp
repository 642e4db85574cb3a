#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/review/hazard_box.hpp"
#include "core/review/jpeg_info.hpp"
#include "core/review/floor_plan.hpp"
#include "core/review/map_plan.hpp"
#include "core/review/report_text.hpp"
#include "core/review/report_exporters.hpp"
#include "core/review/text_codec.hpp"

namespace sitewalk::core::review {

std::vector<FindingView> findingViews(const InspectionSnapshot& s) {
    std::vector<FindingView> views;
    int number = 0;
    for (const auto& f : s.findings) {
        FindingView v;
        v.number = ++number;
        v.finding = &f;
        for (Id id : f.frame_ids)
            if (const auto* t = s.frameById(id)) v.frames.push_back(t);
        std::sort(v.frames.begin(), v.frames.end(),
                  [](const FrameTrace* a, const FrameTrace* b) { return a->frame.index < b->frame.index; });
        for (const auto& c : f.clause_ids) {
            auto it = s.clauses.find(c);
            if (it != s.clauses.end()) v.clauses.push_back(&it->second);
            else v.missing_clauses.push_back(c);
        }
        views.push_back(std::move(v));
    }
    return views;
}

std::string auditSubject(const InspectionSnapshot& s, const std::vector<FindingView>& views, const AuditEntry& e) {
    if (e.entity == AuditEntity::Finding) {
        for (const auto& v : views)
            if (v.finding->id == e.entity_id) return "finding " + findingLabel(v.number);
        return "finding (removed)";
    }
    if (e.entity == AuditEntity::Frame)
        if (const auto* t = s.frameById(e.entity_id)) return "frame " + std::to_string(t->frame.index);
    return std::string(toString(e.entity)) + " " + std::to_string(e.entity_id);
}

std::string timeSpan(const InspectionSnapshot& s, const FindingView& v) {
    if (v.frames.empty()) return "";
    const double a = frameOffset(s, v.frames.front()->frame), b = frameOffset(s, v.frames.back()->frame);
    return v.frames.size() == 1 ? offsetText(a) : offsetText(a) + " - " + offsetText(b);
}

namespace {

std::string fmt(const char* format, double v) {
    return std::string(format) == "%g" ? fixed(v, v < 1 ? 1 : 0) : fixed(v, 1);
}

// The walls of SLAM's grid as one SVG path in cells (y up), defined once in the page and
// placed in each plan with <use>.
std::string wallsDefs(const FloorPlan& fp) {
    if (!fp.grid || fp.walls.empty()) return {};
    std::string d;
    d.reserve(fp.walls.size() * 24);
    for (const auto& r : fp.walls)
        d += "M" + std::to_string(r.x) + " " + std::to_string(r.y) + "h" + std::to_string(r.w) + "v" +
             std::to_string(r.h) + "h-" + std::to_string(r.w) + "z";
    return "<svg width=\"0\" height=\"0\" style=\"position:absolute\" aria-hidden=\"true\"><defs><path id=\"walls\" "
           "fill=\"#4d4d4d\" d=\"" + d + "\"/></defs></svg>\n";
}

// A floor plan as SVG, `w` x `h` pixels: walls, path, start, markers, scale bar and the
// map's up arrow. `only` > 0 shows that finding large and the others faint, through `view`.
std::string planSvg(const FloorPlan& fp, const MapPlan& view, double w, double h, int only, const std::string& label) {
    if (view.empty()) return "<p class=\"muted\">No frame poses were recorded, so there is no plan.</p>";
    const PlanBox box{4, 4, w - 8, h - 8, true};
    const std::string clip = "clip" + std::to_string(only);
    std::string svg = "<svg class=\"" + std::string(only > 0 ? "inset" : "map") + "\" viewBox=\"0 0 " + fmt("%.1f", w) + " " +
                      fmt("%.1f", h) + "\" xmlns=\"http://www.w3.org/2000/svg\" role=\"img\" aria-label=\"" +
                      htmlEscape(label) + "\"><defs><clipPath id=\"" + clip + "\"><rect width=\"" + fmt("%.1f", w) +
                      "\" height=\"" + fmt("%.1f", h) + "\"/></clipPath></defs><rect x=\"0\" y=\"0\" width=\"" + fmt("%.1f", w) +
                      "\" height=\"" + fmt("%.1f", h) + "\" fill=\"#fff\" stroke=\"#999\"/><g clip-path=\"url(#" + clip + ")\">";
    if (fp.grid && !fp.walls.empty()) {
        const auto o = view.toBox({fp.grid->origin_x, fp.grid->origin_y}, box);
        const double s = view.metresToBox(fp.grid->resolution, box);
        svg += "<use href=\"#walls\" transform=\"matrix(" + fixed(s, 4) + " 0 0 " + fixed(-s, 4) + " " + fixed(o.x, 2) + " " +
               fixed(o.y, 2) + ")\"/>";
    } else {
        const auto line = [&](PlanPoint a, PlanPoint b) {
            svg += "<line x1=\"" + fmt("%.1f", a.x) + "\" y1=\"" + fmt("%.1f", a.y) + "\" x2=\"" + fmt("%.1f", b.x) +
                   "\" y2=\"" + fmt("%.1f", b.y) + "\" stroke=\"#e6e6e6\"/>";
        };
        for (double x : view.gridLines(true))
            line(view.toBox({x, view.minCorner().y}, box), view.toBox({x, view.maxCorner().y}, box));
        for (double y : view.gridLines(false))
            line(view.toBox({view.minCorner().x, y}, box), view.toBox({view.maxCorner().x, y}, box));
    }
    svg += "<polyline fill=\"none\" stroke=\"#1565c0\" stroke-width=\"" + std::string(only > 0 ? "1.5" : "2.2") + "\" points=\"";
    for (const auto& p : view.trajectory()) {
        const auto q = view.toBox(p, box);
        svg += fmt("%.1f", q.x) + "," + fmt("%.1f", q.y) + " ";
    }
    svg += "\"/>";
    const auto start = view.toBox(view.trajectory().front(), box);
    svg += "<circle cx=\"" + fmt("%.1f", start.x) + "\" cy=\"" + fmt("%.1f", start.y) +
           "\" r=\"5\" fill=\"#2e7d32\"><title>Start</title></circle>";
    const auto draw = [&](const PlanMarker& m, bool faint) {
        const auto q = view.toBox(m.at, box);
        const double r = faint ? 6 : 9;
        if (m.radius_m > 0 && !faint)
            svg += "<circle cx=\"" + fmt("%.1f", q.x) + "\" cy=\"" + fmt("%.1f", q.y) + "\" r=\"" +
                   fmt("%.1f", std::max(view.metresToBox(m.radius_m, box), r + 2)) +
                   "\" fill=\"none\" stroke=\"#c62828\" stroke-dasharray=\"3 2\"/>";
        svg += "<g><circle cx=\"" + fmt("%.1f", q.x) + "\" cy=\"" + fmt("%.1f", q.y) + "\" r=\"" + fmt("%.1f", r) +
               "\" fill=\"" + (faint ? "#8c8c8c" : "#c62828") + "\" stroke=\"#fff\"/><text x=\"" + fmt("%.1f", q.x) +
               "\" y=\"" + fmt("%.1f", q.y + r * 0.4) + "\" font-size=\"" + fmt("%.1f", r * 1.1) +
               "\" font-weight=\"bold\" text-anchor=\"middle\" fill=\"#fff\">" + std::to_string(m.number) +
               "</text><title>Finding " + std::to_string(m.number) + "</title></g>";
    };
    for (const auto& m : fp.markers)
        if (!m.false_alarm && m.number != only) draw(m, only > 0);
    if (only > 0)
        if (const auto* m = fp.marker(only)) draw(*m, false);
    svg += "</g>";
    const double metres = scaleBarMetres(view, box), len = view.metresToBox(metres, box);
    const double sx = 10, sy = h - 14;
    svg += "<rect x=\"" + fmt("%.1f", sx - 3) + "\" y=\"" + fmt("%.1f", sy - 4) + "\" width=\"" + fmt("%.1f", len + 40) +
           "\" height=\"14\" fill=\"#fff\"/><rect x=\"" + fmt("%.1f", sx) + "\" y=\"" + fmt("%.1f", sy) + "\" width=\"" +
           fmt("%.1f", len / 2) + "\" height=\"4\" fill=\"#000\" stroke=\"#000\"/><rect x=\"" + fmt("%.1f", sx + len / 2) +
           "\" y=\"" + fmt("%.1f", sy) + "\" width=\"" + fmt("%.1f", len / 2) + "\" height=\"4\" fill=\"#fff\" stroke=\"#000\"/>"
           "<text x=\"" + fmt("%.1f", sx + len + 4) + "\" y=\"" + fmt("%.1f", sy + 5) + "\" font-size=\"10\">" +
           fixed(metres, metres < 1 ? 1 : 0) + " m</text>";
    const double ax = w - 16, ay = 10;
    svg += "<polygon points=\"" + fmt("%.1f", ax) + "," + fmt("%.1f", ay) + " " + fmt("%.1f", ax - 6) + "," + fmt("%.1f", ay + 16) +
           " " + fmt("%.1f", ax + 6) + "," + fmt("%.1f", ay + 16) + "\" fill=\"#262626\"/><text x=\"" + fmt("%.1f", ax) +
           "\" y=\"" + fmt("%.1f", ay + 28) + "\" font-size=\"10\" font-weight=\"bold\" text-anchor=\"middle\">N</text></svg>";
    return svg;
}

// B3's box over a photo: a div placed in percentages of the photo (so it sits right at any
// size the page is shown or printed at), with its label above it, or inside it when the box
// touches the photo's top. The photo's holder (.shot) is the div's containing block.
std::string boxOverlay(const HazardBox& hb) {
    const auto pct = [](double v) { return fixed(v * 100, 2) + "%"; };
    std::string cls = hb.tone == BoxTone::Held ? "box held" : "box unsafe";
    if (hb.box.y0 < 0.08) cls += " top";
    if (hb.box.x0 > 0.5) cls += " right";
    const std::string label = htmlEscape(boxLabel(hb));
    return "<div class=\"" + cls + "\" style=\"left:" + pct(hb.box.x0) + ";top:" + pct(hb.box.y0) +
           ";width:" + pct(hb.box.width()) + ";height:" + pct(hb.box.height()) + "\" title=\"" + label +
           "\"><span>" + label + "</span></div>";
}

std::string row(std::initializer_list<std::string> cells, const char* tag = "td") {
    std::string r = "<tr>";
    for (const auto& c : cells) r += std::string("<") + tag + ">" + c + "</" + tag + ">";
    return r + "</tr>\n";
}

constexpr const char* kStyle = R"(
body{font-family:Helvetica,Arial,sans-serif;color:#222;max-width:60em;margin:2em auto;padding:0 1em;line-height:1.4}
h1{font-size:1.8em;margin-bottom:.2em}h2{border-bottom:2px solid #333;padding-bottom:.2em;margin-top:2em}
table{border-collapse:collapse;width:100%;margin:.5em 0}th,td{border:1px solid #bbb;padding:.25em .5em;text-align:left;vertical-align:top;font-size:.9em}
th{background:#eee}.muted{color:#777}.finding{border:1px solid #ccc;border-radius:4px;padding:.5em 1em;margin:1em 0;page-break-inside:avoid}
.tag{display:inline-block;padding:0 .4em;border-radius:3px;background:#eee;margin-right:.4em;font-size:.85em}
.sev4,.sev5{background:#ffcdd2}.status-false_alarm{background:#e0e0e0}.status-confirmed{background:#ffe0b2}.status-resolved{background:#c8e6c9}
.thumbs{display:flex;flex-wrap:wrap;gap:.5em}.thumbs figure{margin:0;width:200px}.thumbs img{width:200px;display:block}
.shot{position:relative;outline:1px solid #999}
.box{position:absolute;box-sizing:border-box;border:2px solid;-webkit-print-color-adjust:exact;print-color-adjust:exact}
.box span{position:absolute;left:-2px;bottom:100%;padding:0 3px;font:bold 10px/1.3 Helvetica,Arial,sans-serif;white-space:nowrap}
.box.top span{bottom:auto;top:0;left:0}.box.right span{left:auto;right:-2px}.box.top.right span{left:auto;right:0}
.legend{font-size:.8em;color:#555;margin:.3em 0}
figcaption{font-size:.8em;color:#555}blockquote{margin:.3em 0 .3em 1em;padding-left:.6em;border-left:3px solid #ccc;color:#444;font-size:.9em;white-space:pre-wrap}
.map{width:100%;max-width:720px;border:1px solid #ccc}.inset{width:400px;max-width:100%}
.thumbs figure.best{width:400px}.thumbs figure.best img{width:400px}.caption{white-space:pre-wrap}.sign{margin-top:3em}
@media print{body{margin:0;max-width:none}h2{page-break-after:avoid}.appendix{page-break-before:always}a{color:inherit}}
@page{size:A4;margin:18mm}
)";

// The boxes' colours, the ones the PDF and the console draw.
std::string boxStyle() {
    const auto hex = [](BoxColour c) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
        return std::string(buf);
    };
    std::string css;
    for (const auto& [cls, tone] : {std::pair{"unsafe", BoxTone::Unsafe}, std::pair{"held", BoxTone::Held}})
        css += std::string(".box.") + cls + "{border-color:" + hex(boxColour(tone)) + "}.box." + cls +
               " span{background:" + hex(boxColour(tone)) + ";color:" + hex(boxTextColour(tone)) + "}\n";
    return css;
}

}  // namespace

std::string exportHtml(const InspectionSnapshot& s, const ProgressFn& progress) {
    const auto views = findingViews(s);
    const auto summary = summarize(s.findings);
    const FloorPlan fp = buildFloorPlan(s, views);
    const auto ranked = riskRanked(views);
    const std::string date = isoDate(s.info.started_at);
    std::string h;
    h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n";
    // Nothing in this page may run or load from outside, whatever the text says.
    h += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; style-src 'unsafe-inline'\">\n";
    h += "<title>Site safety inspection " + htmlEscape(s.info.site) + " " + date + "</title>\n<style>" + kStyle + boxStyle() +
         "</style></head><body>\n";
    h += wallsDefs(fp);

    h += "<h1>Site safety inspection report</h1>\n<p class=\"muted\">Construction site, under 29 CFR 1926 and the "
         "site's own policies</p>\n<table class=\"cover\">\n";
    h += row({"Site", htmlEscape(s.info.site)});
    h += row({"Date of inspection", htmlEscape(isoTime(s.info.started_at))});
    h += row({"Inspector", htmlEscape(s.info.inspector)});
    h += row({"Robot", htmlEscape(s.info.robot)});
    h += row({"Route", htmlEscape(std::string(toString(s.info.source_kind)) + ": " + s.info.source)});
    h += row({"Inspection id", htmlEscape(s.info.uuid)});
    h += row({"Frames", std::to_string(s.frames.size())});
    h += row({"Findings", std::to_string(ranked.size()) + " need action (" + std::to_string(summary.false_alarms) +
                              " marked false alarm by the inspector)"});
    h += "</table>\n";
    h += "<nav><h2>Contents</h2><ol><li><a href=\"#summary\">Executive summary</a></li><li><a href=\"#ranked\">Findings "
         "ranked by risk</a></li><li><a href=\"#plan\">Floor plan of the walk</a></li><li><a href=\"#findings\">Findings</a><ol>";
    for (const auto& v : views)
        h += "<li><a href=\"#finding-" + std::to_string(v.number) + "\">" + findingLabel(v.number) + " " +
             htmlEscape(v.finding->title) + "</a></li>";
    h += "</ol></li><li><a href=\"#appendix\">Appendices</a></li></ol></nav>\n";

    h += "<h2 id=\"summary\">1. Executive summary</h2>\n";
    const std::string model_summary = s.report ? reportSummary(*s.report) : std::string();
    h += "<p class=\"caption\">" +
         htmlEscape(model_summary.empty() ? "The report stage wrote no summary for this inspection." : model_summary) + "</p>\n";
    if (s.site) h += "<p class=\"site-register\">" + htmlEscape(siteStandingLine(*s.site)) + "</p>\n";
    h += "<h3>Findings by category and severity</h3>\n<table><tr><th>Category</th>";
    for (int sev = 5; sev >= 1; --sev) h += "<th>" + std::to_string(sev) + " " + severityWord(sev) + "</th>";
    h += "<th>Total</th></tr>\n";
    for (const auto& [cat, counts] : summary.by_category) {
        int total = counts[0];
        h += "<tr><td>" + htmlEscape(categoryText(cat)) + "</td>";
        for (int sev = 5; sev >= 1; --sev) {
            h += "<td>" + std::to_string(counts[static_cast<std::size_t>(sev)]) + "</td>";
            total += counts[static_cast<std::size_t>(sev)];
        }
        h += "<td>" + std::to_string(total) + "</td></tr>\n";
    }
    h += "</table>\n<p>" + std::to_string(summary.total) + " findings; " + std::to_string(summary.false_alarms) +
         " false alarms are left out of the table.</p>\n<h3>Highest risks</h3>\n<ol>";
    for (std::size_t i = 0; i < ranked.size() && i < 3; ++i) {
        const auto& v = *ranked[i];
        h += "<li><a href=\"#finding-" + std::to_string(v.number) + "\">" + findingLabel(v.number) + " " +
             htmlEscape(v.finding->title) + "</a>: severity " + std::to_string(v.finding->severity) + " (" +
             severityWord(v.finding->severity) + "), " + htmlEscape(placeText(v)) + ".</li>";
    }
    h += ranked.empty() ? "</ol><p>" + htmlEscape(emptyFindingsText(s)) + "</p>\n" : std::string("</ol>\n");

    h += "<h2 id=\"ranked\">2. Findings ranked by risk</h2>\n<table><tr><th>Rank</th><th>No.</th><th>Finding</th><th>Severity</th>"
         "<th>Category</th><th>Status</th><th>Responsible</th><th>Due</th></tr>\n";
    int rank = 0;
    for (const auto* v : ranked) {
        const auto& f = *v->finding;
        h += row({std::to_string(++rank), findingLabel(v->number), htmlEscape(f.title),
                  std::to_string(f.severity) + " " + severityWord(f.severity), htmlEscape(categoryText(f.category)),
                  htmlEscape(statusText(f.status)), htmlEscape(f.responsible), htmlEscape(f.due_date)});
    }
    h += "</table>\n";

    h += "<h2 id=\"plan\">3. Floor plan of the walk</h2>\n" + planSvg(fp, fp.plan, 720, 480, 0, "Floor plan of the walk") +
         "\n<p class=\"legend\">" + htmlEscape(floorPlanLegend(fp)) + "</p>\n";

    h += "<h2 id=\"findings\">4. Findings</h2>\n";
    if (views.empty()) h += "<p>" + htmlEscape(emptyFindingsText(s, "No findings.")) + "</p>\n";
    int done = 0;
    for (const auto& v : views) {
        const auto& f = *v.finding;
        h += "<section class=\"finding\" id=\"finding-" + std::to_string(v.number) + "\">\n<h3>" +
             findingLabel(v.number) + " " + htmlEscape(f.title) + "</h3>\n<p>";
        h += "<span class=\"tag sev" + std::to_string(f.severity) + "\">Severity " + std::to_string(f.severity) + " (" +
             severityWord(f.severity) + ")</span>";
        h += "<span class=\"tag\">" + htmlEscape(categoryText(f.category)) + "</span>";
        h += "<span class=\"tag status-" + htmlEscape(toString(f.status)) + "\">" + htmlEscape(statusText(f.status)) + "</span>";
        if (f.origin == FindingOrigin::Human) h += "<span class=\"tag\">Added by the inspector</span>";
        if (!timeSpan(s, v).empty()) h += "<span class=\"tag\">" + htmlEscape(timeSpan(s, v)) + "</span>";
        h += "</p>\n<p><strong>Location:</strong> " + htmlEscape(placeText(v)) + "</p>\n";
        h += "<p class=\"caption\">" + htmlEscape(f.text) + "</p>\n";
        const auto photos = photoOrder(v);
        h += "<div class=\"thumbs\">";
        bool unsafe = false, held = false;
        for (std::size_t i = 0; i < photos.size() && i < 4; ++i) {
            const auto* t = photos[i];
            h += i == 0 ? "<figure class=\"best\">" : "<figure>";
            const auto bytes = s.readImage(t->frame);
            const auto info = readJpegInfo(bytes);
            if (info && tooLargeToEmbed(*info)) {  // a browser would decode what the header claims
                h += "<p class=\"muted\">Image too large to show: " + pixelSize(*info) + ".</p>";
            } else if (!bytes.empty()) {
                h += "<div class=\"shot\"><img alt=\"Frame " + std::to_string(t->frame.index) +
                     "\" src=\"data:image/jpeg;base64," + base64Encode(bytes) + "\">";
                if (const auto hb = hazardBox(*t)) {
                    h += boxOverlay(*hb);
                    (hb->tone == BoxTone::Held ? held : unsafe) = true;
                }
                h += "</div>";
            }
            h += "<figcaption>Frame " + std::to_string(t->frame.index) + ", t = " +
                 htmlEscape(offsetText(frameOffset(s, t->frame))) + " &middot; " +
                 htmlEscape(traceLabel(*t, 1)) + ", " + htmlEscape(traceLabel(*t, 2)) + ", " +
                 htmlEscape(traceLabel(*t, 3)) + "</figcaption></figure>";
            if (i == 0 && !fp.plan.empty()) {
                const auto* m = fp.marker(v.number);
                h += "<figure class=\"best\">" +
                     planSvg(fp, m ? fp.plan.zoomed(m->at, 5.0) : fp.plan, 400, 300, v.number,
                             "Finding " + std::to_string(v.number) + " on the floor plan") +
                     "<figcaption>Finding " + std::to_string(v.number) + " on the floor plan</figcaption></figure>";
            }
        }
        h += "</div>\n";
        if (photos.size() > 4)
            h += "<p class=\"muted\">" + std::to_string(photos.size() - 4) + " more frames show this hazard.</p>\n";
        if (unsafe || held) h += "<p class=\"legend\">" + htmlEscape(boxLegend(unsafe, held)) + "</p>\n";
        if (!v.clauses.empty() || !v.missing_clauses.empty()) {
            h += "<h4>Requirements cited</h4>\n";
            for (const auto* c : v.clauses)
                h += "<p><strong>" + htmlEscape(citationLabel(c->clause_id)) + "</strong> " + htmlEscape(c->title) +
                     "</p><blockquote>" + htmlEscape(clauseShortText(*c)) + "</blockquote>\n";
            for (const auto& c : v.missing_clauses)
                h += "<p><strong>" + htmlEscape(citationLabel(c)) +
                     "</strong> <span class=\"muted\">(text not in this inspection)</span></p>\n";
        }
        h += "<h4>Corrective action</h4>\n<table>" + row({"Action", htmlEscape(f.corrective_action)}) +
             row({"Responsible person", htmlEscape(f.responsible)}) + row({"Due date", htmlEscape(f.due_date)}) +
             row({"Status", htmlEscape(statusText(f.status))}) +
             row({"Inspector's notes", "<span class=\"caption\">" + htmlEscape(f.notes) + "</span>"}) + "</table>\n";
        const auto reasons = distinctReasons(v);
        if (!reasons.empty() || !v.frames.empty()) {
            h += "<h4>What the assessment saw</h4>\n<ul>";
            for (const auto& r : reasons)
                h += "<li>" + htmlEscape(r.reason) + " <span class=\"muted\">(frame" + (r.frames.size() == 1 ? " " : "s ") +
                     frameNumbers(r.frames) + ")</span></li>";
            for (const auto* t : v.frames)
                if (t->override_)
                    h += "<li>The inspector set frame " + std::to_string(t->frame.index) + " " +
                         htmlEscape(toString(t->override_->label)) +
                         (t->override_->reason.empty() ? "" : ": " + htmlEscape(t->override_->reason)) + "</li>";
            h += "</ul>\n";
            std::vector<int> all;
            for (const auto* t : v.frames) all.push_back(t->frame.index);
            if (!all.empty())
                h += "<p class=\"muted\">Evidence: frame" + std::string(all.size() == 1 ? " " : "s ") + frameNumbers(all, 40) +
                     ".</p>\n";
        }
        h += "</section>\n";
        if (progress && !progress(++done, static_cast<int>(views.size()))) return {};
    }

    h += "<div class=\"appendix\" id=\"appendix\"><h2>Appendix A: frames</h2>\n<details><summary>The table of all " +
         std::to_string(s.frames.size()) + " frames</summary>\n<table><tr><th>Frame</th><th>Time</th><th>Position (m)</th>"
         "<th>Caption</th><th>Model</th><th>Override</th><th>Verdict</th><th>Trace</th></tr>\n";
    for (const auto& t : s.frames) {
        std::string pos = "-";
        if (t.frame.pose)
            pos = fmt("%.1f", t.frame.pose->translation().x()) + ", " + fmt("%.1f", t.frame.pose->translation().y());
        const std::string model = modelText(t);
        h += row({std::to_string(t.frame.index), htmlEscape(offsetText(frameOffset(s, t.frame))), pos,
                  "<span class=\"caption\">" + htmlEscape(t.caption ? t.caption->text : "") + "</span>",
                  htmlEscape(model), htmlEscape(t.override_ ? toString(t.override_->label) : ""), htmlEscape(toString(effectiveLabel(t))),
                  htmlEscape(traceLabel(t, 3))});
    }
    h += "</table></details>\n";
    h += "<h2>Appendix B: edit history</h2>\n";
    if (s.audit.empty()) {
        h += "<p>No edits.</p>\n";
    } else {
        h += "<table><tr><th>When</th><th>Who</th><th>What</th><th>Field</th><th>Old</th><th>New</th></tr>\n";
        for (const auto& e : s.audit)
            h += row({htmlEscape(isoTime(e.at)), htmlEscape(e.who), htmlEscape(auditSubject(s, views, e)),
                      htmlEscape(e.field), htmlEscape(e.old_value), htmlEscape(e.new_value)});
        h += "</table>\n";
    }
    h += "<p class=\"sign\">Inspector: ______________________________ &nbsp; Signature: ______________________ &nbsp; Date: __________</p>\n";
    h += "</div></body></html>\n";
    return h;
}

}  // namespace sitewalk::core::review
