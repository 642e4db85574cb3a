#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/review/hazard_box.hpp"
#include "core/review/jpeg_info.hpp"
#include "core/review/map_plan.hpp"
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

// The walk as an SVG plan: grid, trajectory, and numbered markers for the findings.
std::string mapSvg(const InspectionSnapshot& s, const std::vector<FindingView>& views) {
    std::vector<FrameRecord> frames;
    for (const auto& t : s.frames) frames.push_back(t.frame);
    const MapPlan plan(frames);
    const std::string note =
        plan.leftOff() ? "<p class=\"muted\">" + htmlEscape(plan.leftOffNote()) + "</p>" : std::string();
    if (plan.empty())
        return note.empty() ? "<p class=\"muted\">No frame poses were recorded, so there is no map.</p>" : note;
    const PlanBox box{10, 10, 620, 380, true};
    std::string svg = "<svg class=\"map\" viewBox=\"0 0 640 400\" xmlns=\"http://www.w3.org/2000/svg\" role=\"img\" "
                      "aria-label=\"Plan of the walk\"><rect x=\"0\" y=\"0\" width=\"640\" height=\"400\" fill=\"#fafafa\" stroke=\"#999\"/>";
    const double step = plan.gridStep();
    const auto line = [&](PlanPoint a, PlanPoint b) {
        svg += "<line x1=\"" + fmt("%.1f", a.x) + "\" y1=\"" + fmt("%.1f", a.y) + "\" x2=\"" + fmt("%.1f", b.x) +
               "\" y2=\"" + fmt("%.1f", b.y) + "\" stroke=\"#e2e2e2\"/>";
    };
    for (double x : plan.gridLines(true))
        line(plan.toBox({x, plan.minCorner().y}, box), plan.toBox({x, plan.maxCorner().y}, box));
    for (double y : plan.gridLines(false))
        line(plan.toBox({plan.minCorner().x, y}, box), plan.toBox({plan.maxCorner().x, y}, box));
    svg += "<polyline fill=\"none\" stroke=\"#1565c0\" stroke-width=\"2\" points=\"";
    for (const auto& p : plan.trajectory()) {
        const auto q = plan.toBox(p, box);
        svg += fmt("%.1f", q.x) + "," + fmt("%.1f", q.y) + " ";
    }
    svg += "\"/>";
    const auto start = plan.toBox(plan.trajectory().front(), box);
    svg += "<circle cx=\"" + fmt("%.1f", start.x) + "\" cy=\"" + fmt("%.1f", start.y) +
           "\" r=\"5\" fill=\"#2e7d32\"><title>Start</title></circle>";
    for (const auto& v : views) {
        if (v.finding->status == FindingStatus::FalseAlarm) continue;
        for (const auto* t : v.frames) {
            const auto p = plan.framePosition(t->frame.id);
            if (!p) continue;
            const auto q = plan.toBox(*p, box);
            svg += "<g><circle cx=\"" + fmt("%.1f", q.x) + "\" cy=\"" + fmt("%.1f", q.y) +
                   "\" r=\"8\" fill=\"#c62828\" fill-opacity=\"0.85\"/><text x=\"" + fmt("%.1f", q.x) + "\" y=\"" +
                   fmt("%.1f", q.y + 3.5) + "\" font-size=\"9\" text-anchor=\"middle\" fill=\"#fff\">" +
                   std::to_string(v.number) + "</text></g>";
            break;  // one marker per finding: where it was first seen
        }
    }
    svg += "<text x=\"14\" y=\"392\" font-size=\"10\" fill=\"#555\">grid " + fmt("%g", step) + " m</text></svg>";
    return svg + note;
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
.map{width:100%;max-width:640px;border:1px solid #ccc}.caption{white-space:pre-wrap}.sign{margin-top:3em}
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
    const std::string date = isoDate(s.info.started_at);
    std::string h;
    h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n";
    // Nothing in this page may run or load from outside, whatever the text says.
    h += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; style-src 'unsafe-inline'\">\n";
    h += "<title>Safety inspection " + htmlEscape(s.info.site) + " " + date + "</title>\n<style>" + kStyle + boxStyle() +
         "</style></head><body>\n";

    h += "<h1>Construction site safety inspection</h1>\n<table class=\"cover\">\n";
    h += row({"Site", htmlEscape(s.info.site)});
    h += row({"Date", htmlEscape(isoTime(s.info.started_at))});
    h += row({"Robot", htmlEscape(s.info.robot)});
    h += row({"Inspector", htmlEscape(s.info.inspector)});
    h += row({"Source", htmlEscape(std::string(toString(s.info.source_kind)) + ": " + s.info.source)});
    h += row({"Inspection id", htmlEscape(s.info.uuid)});
    h += row({"Frames", std::to_string(s.frames.size())});
    h += row({"Findings", std::to_string(s.findings.size()) + " (" + std::to_string(summary.false_alarms) +
                              " marked false alarm)"});
    h += "</table>\n";

    h += "<h2>Summary by category and severity</h2>\n<table><tr><th>Category</th>";
    for (int sev = 1; sev <= 5; ++sev) h += "<th>Severity " + std::to_string(sev) + "</th>";
    h += "<th>Total</th></tr>\n";
    for (const auto& [cat, counts] : summary.by_category) {
        int total = 0;
        h += "<tr><td>" + htmlEscape(categoryText(cat)) + "</td>";
        for (int sev = 1; sev <= 5; ++sev) {
            h += "<td>" + std::to_string(counts[static_cast<std::size_t>(sev)]) + "</td>";
            total += counts[static_cast<std::size_t>(sev)];
        }
        total += counts[0];
        h += "<td>" + std::to_string(total) + "</td></tr>\n";
    }
    h += "</table>\n<p>" + std::to_string(summary.total) + " findings; " + std::to_string(summary.false_alarms) +
         " false alarms are left out of the table.</p>\n";

    h += "<h2>Map of the walk</h2>\n" + mapSvg(s, views) + "\n";

    h += "<h2>Findings</h2>\n";
    if (views.empty()) h += "<p>No findings.</p>\n";
    int done = 0;
    for (const auto& v : views) {
        const auto& f = *v.finding;
        h += "<section class=\"finding\" id=\"finding-" + std::to_string(v.number) + "\">\n<h3>" +
             findingLabel(v.number) + " " + htmlEscape(f.title) + "</h3>\n<p>";
        h += "<span class=\"tag status-" + htmlEscape(toString(f.status)) + "\">" + htmlEscape(statusText(f.status)) + "</span>";
        h += "<span class=\"tag sev" + std::to_string(f.severity) + "\">Severity " + std::to_string(f.severity) + "</span>";
        h += "<span class=\"tag\">" + htmlEscape(categoryText(f.category)) + "</span>";
        if (f.origin == FindingOrigin::Human) h += "<span class=\"tag\">Added by the inspector</span>";
        if (!timeSpan(s, v).empty()) h += "<span class=\"tag\">" + htmlEscape(timeSpan(s, v)) + "</span>";
        h += "</p>\n<p class=\"caption\">" + htmlEscape(f.text) + "</p>\n";
        if (!v.frames.empty()) {
            h += "<div class=\"thumbs\">";
            bool unsafe = false, held = false;
            for (const auto* t : v.frames) {
                h += "<figure>";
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
            }
            h += "</div>\n";
            if (unsafe || held) h += "<p class=\"legend\">" + htmlEscape(boxLegend(unsafe, held)) + "</p>\n";
        }
        if (!v.clauses.empty() || !v.missing_clauses.empty()) {
            h += "<h4>OSHA citations</h4>\n";
            for (const auto* c : v.clauses)
                h += "<p><strong>29 CFR " + htmlEscape(c->clause_id) + "</strong> " + htmlEscape(c->title) +
                     "</p><blockquote>" + htmlEscape(c->text) + "</blockquote>\n";
            for (const auto& c : v.missing_clauses)
                h += "<p><strong>29 CFR " + htmlEscape(c) + "</strong> <span class=\"muted\">(text not in this inspection)</span></p>\n";
        }
        if (!v.frames.empty()) {
            h += "<h4>Reasoning trace</h4>\n<table><tr><th>Label</th><th>Model verdict</th><th>Reason</th><th>Inspector</th></tr>\n";
            for (const auto* t : v.frames) {
                const std::string verdict = t->assessment ? std::string(toString(t->assessment->label)) + " (" +
                                                                  std::to_string(t->assessment->severity) + ")"
                                                            : "-";
                const std::string over =
                    t->override_ ? std::string(toString(t->override_->label)) + ": " + t->override_->reason : "";
                h += row({htmlEscape(traceLabel(*t, 3)), htmlEscape(verdict),
                          htmlEscape(t->assessment ? t->assessment->reason : ""), htmlEscape(over)});
            }
            h += "</table>\n";
        }
        h += "<table>" + row({"Corrective action", htmlEscape(f.corrective_action)}) +
             row({"Responsible", htmlEscape(f.responsible)}) + row({"Due", htmlEscape(f.due_date)}) + "</table>\n";
        h += "</section>\n";
        if (progress && !progress(++done, static_cast<int>(views.size()))) return {};
    }

    h += "<div class=\"appendix\"><h2>Appendix A: frames</h2>\n<table><tr><th>Frame</th><th>Time</th><th>Position (m)</th>"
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
    h += "</table>\n";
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
