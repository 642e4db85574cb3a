// The formal PDF inspection report, laid out as a site-safety inspection report: a cover
// to sign, the contents, an executive summary, the findings ranked by risk, the floor plan
// of the walk, one section per finding (place, photos with the hazard's box, citations,
// corrective action, who and by when), and appendices (the per-frame table on request, the
// edit history). Every page says "Page N of M"; the outline (bookmarks) has an entry per
// section and per finding.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <map>

#include "core/review/floor_plan.hpp"
#include "core/review/hazard_box.hpp"
#include "core/review/pdf_layout.hpp"
#include "core/review/report_exporters.hpp"
#include "core/review/report_text.hpp"
#include "core/review/text_codec.hpp"

namespace sitewalk::core::review {
namespace {

using L_ = PdfLayout;

std::string lowerCase(std::string s) {
    for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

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

// One line of the contents, and where it leads.
struct TocEntry {
    std::string text;
    int page = 0;
    double y = 0;
    int level = 0;
};

// The document's structure as it is laid out: contents lines and outline entries.
struct Structure {
    PdfLayout& L;
    std::vector<TocEntry> toc;
    int findings_outline = -1;

    // A section heading at the cursor, with its contents line and bookmark.
    void section(const std::string& text, double size = 15) {
        L.heading(text, size);
        add(text, 0, size);
    }
    void add(const std::string& text, int level, double size) {
        const double y = L.y() + size * 1.7;
        toc.push_back({text, L.page(), y, level});
        const int id = L.writer().addOutline(text, L.page(), y, level == 0 ? -1 : findings_outline);
        if (level == 0) last_section = id;
    }
    int last_section = -1;
};

// B3's box over a photo drawn at (x, y) with size (w, h) points: a stroked rectangle in the
// photo's own place (the JPEG is embedded as it is) and a tag with the category above its
// top-left corner, or just inside it when the box touches the photo's top.
void drawHazardBox(PdfWriter& pdf, double x, double y, double w, double h, const HazardBox& hb, double size = 5.5) {
    const auto c = boxColour(hb.tone);
    const double bx = x + hb.box.x0 * w, by = y + (1 - hb.box.y1) * h;  // PDF's y goes up
    const double bw = hb.box.width() * w, bh = hb.box.height() * h;
    pdf.setStrokeColor(c.r / 255.0, c.g / 255.0, c.b / 255.0);
    pdf.setLineWidth(size > 6 ? 2.0 : 1.2);
    pdf.rect(bx, by, bw, bh, false, true);

    const double pad = 1.5, tag_h = size + 2 * pad;
    const std::string label = elide(toWinAnsi(boxLabel(hb)), PdfFont::HelveticaBold, size, w - 2 * pad);
    const double tag_w = textWidth(label, PdfFont::HelveticaBold, size) + 2 * pad;
    const double tag_x = std::max(x, std::min(bx, x + w - tag_w));
    const double top = by + bh;
    const double tag_y = top + tag_h <= y + h ? top - 0.6 : top - tag_h;  // on the line, or inside
    pdf.setFillColor(c.r / 255.0, c.g / 255.0, c.b / 255.0);
    pdf.rect(tag_x, tag_y, tag_w, tag_h, true, false);
    const auto t = boxTextColour(hb.tone);
    pdf.setFillColor(t.r / 255.0, t.g / 255.0, t.b / 255.0);
    pdf.text(tag_x + pad, tag_y + pad + size * 0.15, PdfFont::HelveticaBold, size, label);
    pdf.setFillColor(0, 0, 0);
}

// A numbered marker: a filled disc with the number in white.
void marker(PdfWriter& w, PlanPoint q, double r, int number, bool faint) {
    if (faint) w.setFillColor(0.55, 0.55, 0.55);
    else w.setFillColor(0.78, 0.1, 0.1);
    w.setStrokeColor(1, 1, 1);
    w.setLineWidth(0.8);
    w.circle(q.x, q.y, r, true, true);
    const std::string n = std::to_string(number);
    const double size = r * 1.15;
    w.setFillColor(1, 1, 1);
    w.text(q.x - textWidth(n, PdfFont::HelveticaBold, size) / 2, q.y - size * 0.36, PdfFont::HelveticaBold, size, n);
}

// The floor plan in `box`: SLAM's walls (the form `walls`, in cells), the path, the start,
// the findings' markers, a scale bar and the map's up arrow. `only` > 0 shows that finding
// large and the others faint, through `view` (a window of the plan).
void drawPlan(PdfWriter& w, const FloorPlan& fp, const MapPlan& view, const PlanBox& box, int walls, int only) {
    w.setFillColor(1, 1, 1);
    w.setStrokeColor(0.55, 0.55, 0.55);
    w.setLineWidth(0.6);
    w.rect(box.x, box.y, box.width, box.height, true, true);
    if (view.empty()) {
        w.setFillColor(0.4, 0.4, 0.4);
        w.text(box.x + 6, box.y + box.height / 2, PdfFont::Helvetica, 8, "No poses recorded");
        w.setFillColor(0, 0, 0);
        return;
    }
    const PlanBox inner{box.x + 4, box.y + 4, box.width - 8, box.height - 8, false};
    w.clipRect(box.x, box.y, box.width, box.height);
    if (walls >= 0 && fp.grid) {
        const auto o = view.toBox({fp.grid->origin_x, fp.grid->origin_y}, inner);
        const double s = view.metresToBox(fp.grid->resolution, inner);
        w.drawForm(walls, s, s, o.x, o.y);
    } else {
        // No walls to recognise the site by: a light grid gives the distances instead.
        w.setStrokeColor(0.9, 0.9, 0.9);
        w.setLineWidth(0.3);
        for (double x : view.gridLines(true)) {
            const auto a = view.toBox({x, view.minCorner().y}, inner), b = view.toBox({x, view.maxCorner().y}, inner);
            w.line(a.x, a.y, b.x, b.y);
        }
        for (double y : view.gridLines(false)) {
            const auto a = view.toBox({view.minCorner().x, y}, inner), b = view.toBox({view.maxCorner().x, y}, inner);
            w.line(a.x, a.y, b.x, b.y);
        }
    }
    std::vector<double> xy;
    for (const auto& p : view.trajectory()) {
        const auto q = view.toBox(p, inner);
        xy.push_back(q.x);
        xy.push_back(q.y);
    }
    w.setStrokeColor(0.08, 0.4, 0.75);
    w.setLineWidth(only > 0 ? 1.0 : 1.6);
    w.polyline(xy);
    const auto start = view.toBox(view.trajectory().front(), inner);
    w.setFillColor(0.18, 0.55, 0.2);
    w.circle(start.x, start.y, only > 0 ? 3 : 4, true, false);

    const double r = only > 0 ? 6.5 : 7.5;
    const auto draw = [&](const PlanMarker& m, bool faint) {
        const auto q = view.toBox(m.at, inner);
        if (m.radius_m > 0 && !faint) {
            w.setStrokeColor(0.78, 0.1, 0.1);
            w.setLineWidth(0.8);
            w.setDash(2, 1.5);
            w.circle(q.x, q.y, std::max(view.metresToBox(m.radius_m, inner), r + 1.5), false, true);
            w.setDash(0, 0);
        }
        marker(w, q, faint ? r * 0.7 : r, m.number, faint);
    };
    for (const auto& m : fp.markers)
        if (!m.false_alarm && m.number != only) draw(m, only > 0);
    if (only > 0)
        if (const auto* m = fp.marker(only)) draw(*m, false);
    w.restore();

    // Scale bar, bottom left: black and white halves and the length.
    const double metres = scaleBarMetres(view, inner);
    const double len = view.metresToBox(metres, inner);
    const double sx = box.x + 8, sy = box.y + 8;
    w.setFillColor(1, 1, 1);
    w.rect(sx - 3, sy - 3, len + 6 + 30, 14, true, false);
    w.setStrokeColor(0, 0, 0);
    w.setLineWidth(0.5);
    w.setFillColor(0, 0, 0);
    w.rect(sx, sy, len / 2, 3, true, true);
    w.setFillColor(1, 1, 1);
    w.rect(sx + len / 2, sy, len / 2, 3, true, true);
    w.setFillColor(0, 0, 0);
    w.text(sx + len + 3, sy - 0.5, PdfFont::Helvetica, 7, fixed(metres, metres < 1 ? 1 : 0) + " m");
    // The map's up arrow, top right.
    const double ax = box.x + box.width - 14, ay = box.y + box.height - 30;
    w.setFillColor(0.15, 0.15, 0.15);
    const double tri[] = {ax, ay + 18, ax - 5, ay + 4, ax + 5, ay + 4};
    w.polygon(tri, true, false);
    w.text(ax - textWidth("N", PdfFont::HelveticaBold, 7) / 2, ay - 5, PdfFont::HelveticaBold, 7, "N");
    w.setFillColor(0, 0, 0);
}

int wallForm(PdfWriter& w, const FloorPlan& fp) {
    if (!fp.grid || fp.walls.empty()) return -1;
    const int form = w.beginForm(0, 0, fp.grid->width, fp.grid->height);
    w.setFillColor(0.3, 0.3, 0.3);
    std::vector<double> r;
    r.reserve(fp.walls.size() * 4);
    for (const auto& c : fp.walls) {
        r.push_back(c.x);
        r.push_back(c.y);
        r.push_back(c.w);
        r.push_back(c.h);
    }
    w.fillRects(r);
    w.endForm();
    return form;
}

std::string routeText(const InspectionSnapshot& s, const MapPlan& plan) {
    std::string r = std::string(toString(s.info.source_kind)) + ": " + s.info.source;
    double metres = 0;
    const auto& t = plan.trajectory();
    for (std::size_t i = 1; i < t.size(); ++i) metres += std::hypot(t[i].x - t[i - 1].x, t[i].y - t[i - 1].y);
    if (!s.frames.empty()) {
        const double span = frameOffset(s, s.frames.back().frame);
        r += "; " + std::to_string(s.frames.size()) + " frames over " + offsetText(span);
        if (metres > 0) r += ", " + fixed(metres, 0) + " m walked";
    }
    return r;
}

void cover(PdfLayout& L, const InspectionSnapshot& s, const std::vector<FindingView>& views, const MapPlan& plan) {
    L.newPage();
    auto& w = L.writer();
    w.setFillColor(0.75, 0.1, 0.1);
    w.rect(0, 742, PdfWriter::kA4Width, 6, true, false);
    w.setFillColor(0.1, 0.1, 0.1);
    w.text(L_::kLeft, 700, PdfFont::HelveticaBold, 24, "Site Safety Inspection Report");
    w.text(L_::kLeft, 678, PdfFont::Helvetica, 12.5, "Construction site, under 29 CFR 1926 and the site's own policies");
    L.setY(650);
    L.field("Site", s.info.site, 11);
    L.field("Date of inspection", isoTime(s.info.started_at), 11);
    L.field("Inspector", s.info.inspector, 11);
    L.field("Robot", s.info.robot, 11);
    L.field("Route", routeText(s, plan), 11);
    L.field("Inspection id", s.info.uuid, 11);
    if (s.report) L.field("Report drafted", isoTime(s.report->created_at), 11);

    // The result at a glance.
    const auto ranked = riskRanked(views);
    std::array<int, 6> by{};
    for (const auto* v : ranked) ++by[(v->finding->severity >= 1 && v->finding->severity <= 5) ? v->finding->severity : 0];
    const int false_alarms = static_cast<int>(views.size() - ranked.size());
    L.gap(16);
    const double top = L.y();
    const bool failed = analysisCounts(s).failedEntirely();
    std::string result = std::to_string(ranked.size()) + (ranked.size() == 1 ? " finding needs" : " findings need") + " action:";
    if (ranked.empty())
        result = failed ? "The analysis failed: no frame could be assessed." : "No finding needs action.";
    std::string counts;
    for (int sev = 5; sev >= 0; --sev)
        if (by[static_cast<std::size_t>(sev)] > 0)
            counts += (counts.empty() ? "" : ", ") + std::to_string(by[static_cast<std::size_t>(sev)]) + " " +
                      lowerCase(severityWord(sev));
    w.setFillColor(0.96, 0.94, 0.92);
    w.rect(L_::kLeft, top - 58, L_::kWidth, 58, true, false);
    w.setFillColor(0.1, 0.1, 0.1);
    w.text(L_::kLeft + 10, top - 20, PdfFont::HelveticaBold, 13, toWinAnsi(result));
    w.text(L_::kLeft + 10, top - 37, PdfFont::Helvetica, 10.5, toWinAnsi(counts.empty() ? "-" : counts));
    w.text(L_::kLeft + 10, top - 51, PdfFont::Helvetica, 9,
           toWinAnsi(std::to_string(false_alarms) + " marked false alarm by the inspector; " +
                     std::to_string(s.frames.size()) + " frames recorded."));
    L.setY(top - 74);
    L.paragraph("The findings in this report were drafted by a chain of AI models (caption, regulation "
                "retrieval and rules, per-frame assessment, report) and reviewed by the inspector, who "
                "confirmed, edited or rejected each one. Each finding names the frames it rests on and "
                "the trace labels (e.g. B16-3AB) that lead back to the evidence.", PdfFont::Helvetica, 9.5);
    w.setLineWidth(0.6);
    w.setStrokeColor(0, 0, 0);
    for (const auto& [y, who] : {std::pair{170.0, "Inspector"}, std::pair{110.0, "Site manager"}}) {
        w.line(L_::kLeft, y, 330, y);
        w.line(370, y, L_::kRight, y);
        w.setFillColor(0, 0, 0);
        w.text(L_::kLeft, y - 12, PdfFont::Helvetica, 9, std::string(who) + ": name and signature");
        w.text(370, y - 12, PdfFont::Helvetica, 9, "Date");
    }
}

// The contents, written on the pages kept for them once every section has its page.
void contents(PdfLayout& L, const Structure& st, int first_page, int pages) {
    auto& w = L.writer();
    int page = first_page;
    w.selectPage(page);
    double y = L_::kTop - 22 - 20;
    w.setFillColor(0, 0, 0);
    w.text(L_::kLeft, y, PdfFont::HelveticaBold, 15, "Contents");
    y -= 26;
    for (const auto& e : st.toc) {
        const double size = e.level == 0 ? 10.5 : 9.5;
        if (y < L_::kBottom + 10) {
            if (page + 1 >= first_page + pages) break;
            w.selectPage(++page);
            y = L_::kTop - 30;
        }
        const PdfFont font = e.level == 0 ? PdfFont::HelveticaBold : PdfFont::Helvetica;
        const double indent = e.level == 0 ? 0 : 18;
        const std::string num = std::to_string(e.page + 1);
        const double num_w = textWidth(num, PdfFont::Helvetica, size);
        const std::string text = elide(toWinAnsi(e.text), font, size, L_::kWidth - indent - num_w - 30);
        w.text(L_::kLeft + indent, y, font, size, text);
        // Dot leaders to the page number.
        const double from = L_::kLeft + indent + textWidth(text, font, size) + 4, to = L_::kRight - num_w - 4;
        const double dot = textWidth(".", PdfFont::Helvetica, size);
        std::string dots;
        for (double x = from; x + dot < to; x += dot) dots += '.';
        w.setFillColor(0.5, 0.5, 0.5);
        w.text(from, y, PdfFont::Helvetica, size, dots);
        w.setFillColor(0, 0, 0);
        w.text(L_::kRight - num_w, y, PdfFont::Helvetica, size, num);
        w.addLink(L_::kLeft, y - 3, L_::kWidth, size + 4, e.page, e.y);
        y -= size * 1.75;
    }
}

void executiveSummary(Structure& st, const InspectionSnapshot& s, const std::vector<FindingView>& views) {
    auto& L = st.L;
    L.newPage();
    st.section("1. Executive summary");
    L.paragraph("Summary", PdfFont::HelveticaBold, 10.5);
    const std::string summary = s.report ? reportSummary(*s.report) : std::string();
    L.paragraph(summary.empty() ? "The report stage wrote no summary for this inspection." : summary,
                PdfFont::Helvetica, 10);
    if (s.site) {
        L.gap(4);
        L.paragraph(siteStandingLine(*s.site), PdfFont::Helvetica, 10);
    }
    L.gap(6);

    L.paragraph("Findings by category and severity", PdfFont::HelveticaBold, 10.5);
    const auto sum = summarize(s.findings);
    std::vector<PdfLayout::Column> cols{{"Category", 125}};
    for (int sev = 5; sev >= 1; --sev) cols.push_back({std::to_string(sev) + " " + severityWord(sev), 62});
    cols.push_back({"Total", 60});
    std::vector<std::vector<std::string>> rows;
    std::array<int, 6> col_total{};
    int grand = 0;
    for (const auto& [cat, counts] : sum.by_category) {
        std::vector<std::string> r{categoryText(cat)};
        int total = counts[0];
        for (std::size_t sev = 5; sev >= 1; --sev) {
            r.push_back(counts[sev] ? std::to_string(counts[sev]) : "-");
            total += counts[sev];
            col_total[sev] += counts[sev];
        }
        r.push_back(std::to_string(total));
        grand += total;
        rows.push_back(std::move(r));
    }
    std::vector<std::string> all{"All categories"};
    for (std::size_t sev = 5; sev >= 1; --sev) all.push_back(std::to_string(col_total[sev]));
    all.push_back(std::to_string(grand));
    rows.push_back(std::move(all));
    L.table(cols, rows, 9);
    L.paragraph(std::to_string(sum.false_alarms) + " findings marked false alarm by the inspector are left out.",
                PdfFont::Helvetica, 8.5);
    L.gap(6);

    L.paragraph("Highest risks", PdfFont::HelveticaBold, 10.5);
    const auto ranked = riskRanked(views);
    if (ranked.empty()) L.paragraph(emptyFindingsText(s, "None: no finding needs action."));
    for (std::size_t i = 0; i < ranked.size() && i < 3; ++i) {
        const auto& v = *ranked[i];
        const auto& f = *v.finding;
        L.paragraph(findingLabel(v.number) + "  " + f.title, PdfFont::HelveticaBold, 9.5, 8);
        L.paragraph("Severity " + std::to_string(f.severity) + " (" + severityWord(f.severity) + "), " +
                        categoryText(f.category) + ", " + statusText(f.status) + ". Where: " + placeText(v) + ".",
                    PdfFont::Helvetica, 9, 16);
        if (!f.corrective_action.empty()) L.paragraph("Action: " + f.corrective_action, PdfFont::Helvetica, 9, 16);
    }
}

void rankedTable(Structure& st, const InspectionSnapshot& s, const std::vector<FindingView>& views) {
    auto& L = st.L;
    L.gap(10);
    st.section("2. Findings ranked by risk");
    const auto ranked = riskRanked(views);
    if (ranked.empty()) {
        L.paragraph(emptyFindingsText(s));
        return;
    }
    std::vector<std::vector<std::string>> rows;
    int rank = 0;
    for (const auto* v : ranked) {
        const auto& f = *v->finding;
        rows.push_back({std::to_string(++rank), findingLabel(v->number), f.title,
                        std::to_string(f.severity) + " " + severityWord(f.severity), categoryText(f.category),
                        statusText(f.status), f.responsible.empty() ? "-" : f.responsible, f.due_date.empty() ? "-" : f.due_date});
    }
    L.table({{"Rank", 30}, {"No.", 30}, {"Finding", 150}, {"Severity", 55}, {"Category", 58}, {"Status", 50},
             {"Responsible", 70}, {"Due", 52}},
            rows, 8.5, 3);
}

void floorPlanSection(Structure& st, const FloorPlan& fp, int walls) {
    auto& L = st.L;
    L.newPage();
    st.section("3. Floor plan of the walk");
    const double h = 470;
    drawPlan(L.writer(), fp, fp.plan, {L_::kLeft, L.y() - h, L_::kWidth, h, false}, walls, 0);
    L.setY(L.y() - h - 6);
    L.paragraph(floorPlanLegend(fp), PdfFont::Helvetica, 8.5);
}

void photo(PdfWriter& w, Images& images, const InspectionSnapshot& s, const FrameTrace& t, double x, double top,
           double bw, double bh, double tag, bool& unsafe, bool& held) {
    const int h = images.get(t.frame);
    if (h >= 0) {
        const auto [iw, ih] = images.sizes[h];
        const double scale = std::min(bw / iw, bh / ih);
        const double dw = iw * scale, dh = ih * scale;
        const double ix = x, iy = top - dh;
        w.image(h, ix, iy, dw, dh);
        if (const auto hb = hazardBox(t)) {
            drawHazardBox(w, ix, iy, dw, dh, *hb, tag);
            (hb->tone == BoxTone::Held ? held : unsafe) = true;
        }
    } else {
        w.setFillColor(0.9, 0.9, 0.9);
        w.rect(x, top - bh, bw, bh, true, false);
        w.setFillColor(0.4, 0.4, 0.4);
        if (const auto big = images.too_large.find(t.frame.id); big != images.too_large.end()) {
            w.text(x + 8, top - bh / 2 + 5, PdfFont::Helvetica, 7.5, "image too large to show:");
            w.text(x + 8, top - bh / 2 - 5, PdfFont::Helvetica, 7.5, big->second);
        } else {
            w.text(x + 8, top - bh / 2, PdfFont::Helvetica, 7.5, "image unavailable");
        }
    }
    w.setFillColor(0, 0, 0);
    w.text(x, top - bh - 9, PdfFont::HelveticaBold, 7,
           toWinAnsi("Frame " + std::to_string(t.frame.index) + ", t = " + offsetText(frameOffset(s, t.frame))));
    w.setFillColor(0.35, 0.35, 0.35);
    w.text(x, top - bh - 17, PdfFont::Helvetica, 6.5,
           toWinAnsi(traceLabel(t, 1) + "  " + traceLabel(t, 2) + "  " + traceLabel(t, 3)));
    w.setFillColor(0, 0, 0);
}

void finding(Structure& st, Images& images, const InspectionSnapshot& s, const FloorPlan& fp, int walls,
             const FindingView& v) {
    auto& L = st.L;
    const auto& f = *v.finding;
    L.newPage();
    L.heading(findingLabel(v.number) + "  " + f.title, 13);
    st.add(findingLabel(v.number) + "  " + f.title, 1, 13);
    std::string meta = "Severity " + std::to_string(f.severity) + " (" + severityWord(f.severity) + ")  |  " +
                       categoryText(f.category) + "  |  Status: " + statusText(f.status);
    if (!timeSpan(s, v).empty())
        meta += "  |  Seen " + timeSpan(s, v) + " in " + std::to_string(v.frames.size()) +
                (v.frames.size() == 1 ? " frame" : " frames");
    if (f.origin == FindingOrigin::Human) meta += "  |  Added by the inspector";
    L.paragraph(meta, PdfFont::HelveticaBold, 8.5);
    L.field("Location", placeText(v));
    if (!f.text.empty()) {
        L.gap(2);
        L.paragraph(f.text, PdfFont::Helvetica, 9.5);
    }

    // The best photo large, this finding on the floor plan beside it, then up to three more.
    auto& w = L.writer();
    const auto photos = photoOrder(v);
    bool unsafe = false, held = false;
    if (!photos.empty() || !fp.plan.empty()) {
        const double pw = 300, ph = 225, cap = 22;
        L.need(ph + cap + 6);
        const double top = L.y() - 4;
        if (!photos.empty()) photo(w, images, s, *photos.front(), L_::kLeft, top, pw, ph, 8, unsafe, held);
        const double mx = L_::kLeft + (photos.empty() ? 0 : pw + 12), mw = L_::kRight - mx;
        if (!fp.plan.empty()) {
            const auto* m = fp.marker(v.number);
            const MapPlan view = m ? fp.plan.zoomed(m->at, 5.0) : fp.plan;
            drawPlan(w, fp, view, {mx, top - ph, mw, ph, false}, walls, v.number);
            w.setFillColor(0.35, 0.35, 0.35);
            w.text(mx, top - ph - 9, PdfFont::Helvetica, 7,
                   m ? (m->placed ? "Finding " + std::to_string(v.number) + " on the floor plan (ring: within " +
                                        fixed(m->radius_m, 1) + " m)"
                                  : "Where the robot first saw finding " + std::to_string(v.number))
                     : "This finding has no place on the plan");
            w.setFillColor(0, 0, 0);
        }
        L.setY(top - ph - cap);
    }
    if (photos.size() > 1) {
        const double tw = 155, th = 116, cap = 22;
        L.need(th + cap + 4);
        const double top = L.y() - 2;
        double x = L_::kLeft;
        for (std::size_t i = 1; i < photos.size() && i <= 3; ++i, x += tw + 15)
            photo(w, images, s, *photos[i], x, top, tw, th, 6, unsafe, held);
        L.setY(top - th - cap);
        if (photos.size() > 4)
            L.paragraph(std::to_string(photos.size() - 4) + " more frames show this hazard (listed below).",
                        PdfFont::Helvetica, 7.5);
    }
    if (unsafe || held) L.paragraph(boxLegend(unsafe, held), PdfFont::Helvetica, 7.5);

    if (!v.clauses.empty() || !v.missing_clauses.empty()) {
        L.gap(4);
        L.paragraph("Requirements cited", PdfFont::HelveticaBold, 10);
        for (const auto* c : v.clauses) {
            L.paragraph(citationLabel(c->clause_id) + (c->title.empty() ? "" : "  " + c->title), PdfFont::HelveticaBold,
                        9, 8);
            L.paragraph(clauseShortText(*c), PdfFont::Helvetica, 8.5, 16);
        }
        for (const auto& c : v.missing_clauses)
            L.paragraph(citationLabel(c) + "  (clause text not in this inspection)", PdfFont::HelveticaBold, 9, 8);
    }

    L.gap(4);
    L.paragraph("Corrective action", PdfFont::HelveticaBold, 10);
    L.field("Action", f.corrective_action);
    L.field("Responsible person", f.responsible);
    L.field("Due date", f.due_date);
    L.field("Status", statusText(f.status));
    L.field("Inspector's notes", f.notes);

    const auto reasons = distinctReasons(v);
    if (!reasons.empty() || !v.frames.empty()) {
        L.gap(4);
        L.paragraph("What the assessment saw", PdfFont::HelveticaBold, 10);
        for (const auto& r : reasons)
            L.paragraph("\xE2\x80\xA2 " + r.reason + "  (frame" + (r.frames.size() == 1 ? " " : "s ") +
                            frameNumbers(r.frames) + ")",
                        PdfFont::Helvetica, 8.5, 8);
        for (const auto* t : v.frames)
            if (t->override_)
                L.paragraph("\xE2\x80\xA2 The inspector set frame " + std::to_string(t->frame.index) + " " +
                                toString(t->override_->label) + (t->override_->reason.empty() ? "" : ": " + t->override_->reason),
                            PdfFont::Helvetica, 8.5, 8);
        std::vector<int> all;
        for (const auto* t : v.frames) all.push_back(t->frame.index);
        if (!all.empty())
            L.paragraph("Evidence: frame" + std::string(all.size() == 1 ? " " : "s ") + frameNumbers(all, 40) +
                            " (trace labels B<frame>-1, -2, -3 in the console and the JSON export).",
                        PdfFont::Helvetica, 7.5, 8);
        if (!f.flags.empty()) L.paragraph("Checked by SiteWalk: " + f.flags, PdfFont::Helvetica, 7.5, 8);
    }
}

}  // namespace

std::string exportPdf(const InspectionSnapshot& s, const ProgressFn& progress, bool frame_table) {
    PdfWriter w;
    PdfLayout L(w, "Site safety inspection - " + s.info.site + " - " + isoDate(s.info.started_at));
    Images images{w, s, {}, {}, {}};
    const auto views = findingViews(s);
    const FloorPlan fp = buildFloorPlan(s, views);
    const int walls = wallForm(w, fp);
    Structure st{L, {}, -1};
    const int total = static_cast<int>(views.size()) + 2;
    int done = 0;

    cover(L, s, views, fp.plan);
    // The contents: a line per section and per finding, 36 to a page (at 9.5 and 10.5 points).
    const int toc_lines = 7 + static_cast<int>(views.size());
    const int toc_pages = 1 + toc_lines / 36;
    const int toc_first = w.pageCount();
    for (int i = 0; i < toc_pages; ++i) L.newPage();
    w.addOutline("Cover", 0, PdfLayout::kTop);
    w.addOutline("Contents", toc_first, PdfLayout::kTop);

    executiveSummary(st, s, views);
    rankedTable(st, s, views);
    floorPlanSection(st, fp, walls);
    if (progress && !progress(++done, total)) return {};

    L.newPage();
    st.section("4. Findings");
    st.findings_outline = st.last_section;
    L.paragraph(views.empty() ? emptyFindingsText(s, "No findings.")
                              : "One section per finding, in the order the report stage wrote them; section 2 ranks "
                                "them by risk. Photos show the hazard's box where the assessment drew one.");
    for (const auto& v : views) {
        finding(st, images, s, fp, walls, v);
        if (progress && !progress(++done, total)) return {};
    }

    L.newPage();
    char appendix = 'A';
    if (frame_table) {
        st.section(std::string("Appendix ") + appendix++ + ". Frame table", 14);
        std::vector<std::vector<std::string>> rows;
        for (const auto& t : s.frames) {
            const std::string pos = t.frame.pose ? fixed(t.frame.pose->translation().x(), 1) + ", " +
                                                       fixed(t.frame.pose->translation().y(), 1)
                                                 : "-";
            rows.push_back({std::to_string(t.frame.index), offsetText(frameOffset(s, t.frame)), pos, modelText(t),
                            t.override_ ? toString(t.override_->label) : "", toString(effectiveLabel(t)), traceLabel(t, 3),
                            t.caption ? t.caption->text : ""});
        }
        L.table({{"Frame", 30}, {"Time", 40}, {"x, y (m)", 50}, {"Model", 52}, {"Override", 42}, {"Verdict", 40},
                 {"Trace", 48}, {"Caption", 193}}, rows, 6.5, 2);
        L.gap(10);
    }
    st.section(std::string("Appendix ") + appendix + ". Edit history", 14);
    if (s.audit.empty()) {
        L.paragraph("No edits.");
    } else {
        std::vector<std::vector<std::string>> edits;
        for (const auto& e : s.audit)
            edits.push_back({isoTime(e.at), e.who, auditSubject(s, views, e), e.field, e.old_value, e.new_value});
        L.table({{"When", 80}, {"Who", 60}, {"What", 55}, {"Field", 70}, {"Old", 115}, {"New", 115}}, edits, 7, 3);
    }
    if (!frame_table)
        L.paragraph("Every frame's verdict, caption and trace is in the JSON export; the CSV checklist lists each "
                    "finding's frames. sitewalk-cli export --frame-table adds the frame table to this report.",
                    PdfFont::Helvetica, 8);

    contents(L, st, toc_first, toc_pages);
    L.numberPages();
    if (progress) progress(total, total);

    PdfMetadata meta;
    meta.title = "Site safety inspection " + s.info.site + " " + isoDate(s.info.started_at);
    meta.author = s.info.inspector;
    meta.subject = "Construction site safety inspection (29 CFR 1926 and site policies)";
    meta.creator = "SiteWalk";
    std::string d = isoTime(s.info.started_at);  // D:YYYYMMDDHHmmSSZ, deterministic per inspection
    d.erase(std::remove_if(d.begin(), d.end(), [](char c) { return c == '-' || c == ':' || c == 'T'; }), d.end());
    meta.creation_date = "D:" + d;
    return w.finish(meta);
}

}  // namespace sitewalk::core::review
