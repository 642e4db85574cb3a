#include "app/gui/hazard_state.hpp"

#include <QCoreApplication>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "app/gui/hazard_icon.hpp"

namespace sitewalk::gui {

using core::RegisterDecision;
using core::RegisterState;

HazardState hazardStateOf(RegisterState visit_state, RegisterDecision decision, bool suppressed) {
    if (decision == RegisterDecision::Resolved) return HazardState::Resolved;
    if (decision == RegisterDecision::FalseAlarm || suppressed) return HazardState::FalseAlarm;
    switch (visit_state) {
        case RegisterState::New: return HazardState::New;
        case RegisterState::SeenAgain: return HazardState::SeenAgain;
        case RegisterState::NotSeen: return HazardState::NotSeen;
        case RegisterState::NotCovered: return HazardState::NotCovered;
    }
    return HazardState::New;
}

QColor hazardStateColour(HazardState s) {
    // Okabe and Ito's palette: told apart with any of the common colour vision deficiencies.
    switch (s) {
        case HazardState::New: return {213, 94, 0};          // vermilion
        case HazardState::SeenAgain: return {204, 121, 167};  // reddish purple
        case HazardState::NotSeen: return {0, 114, 178};      // blue
        case HazardState::NotCovered: return {110, 110, 110}; // grey: nothing known this time
        case HazardState::Resolved: return {0, 158, 115};     // bluish green
        case HazardState::FalseAlarm: return {150, 150, 150}; // light grey
    }
    return {110, 110, 110};
}

QString hazardStateTitle(HazardState s) {
    switch (s) {
        case HazardState::New: return QCoreApplication::translate("HazardState", "New");
        case HazardState::SeenAgain: return QCoreApplication::translate("HazardState", "Seen again");
        case HazardState::NotSeen: return QCoreApplication::translate("HazardState", "Not seen where it was");
        case HazardState::NotCovered: return QCoreApplication::translate("HazardState", "Not covered this visit");
        case HazardState::Resolved: return QCoreApplication::translate("HazardState", "Resolved");
        case HazardState::FalseAlarm: return QCoreApplication::translate("HazardState", "False alarm");
    }
    return {};
}

bool hazardStatePresent(HazardState s) { return s == HazardState::New || s == HazardState::SeenAgain; }

const RegisterMark* SiteRegisterView::forFinding(core::Id finding_id) const {
    if (finding_id == 0) return nullptr;
    for (const auto& m : marks)
        if (m.finding_id == finding_id) return &m;
    return nullptr;
}

std::vector<int> registerMarkerNumbers(const SiteRegisterView& view, const std::vector<core::Id>& plan_finding_ids) {
    std::vector<int> numbers;
    numbers.reserve(view.marks.size());
    for (const auto& m : view.marks) {
        const auto it = std::find(plan_finding_ids.begin(), plan_finding_ids.end(), m.finding_id);
        numbers.push_back(m.finding_id != 0 && it != plan_finding_ids.end()
                              ? static_cast<int>(it - plan_finding_ids.begin()) + 1
                              : 0);
    }
    return numbers;
}

std::optional<SiteRegisterView> readSiteRegister(const core::InspectionStore& inspection,
                                                 const std::filesystem::path& sites_root) {
    const auto visit_record = inspection.siteVisit();
    if (!visit_record || !visit_record->frame_is_site) return std::nullopt;
    if (!std::filesystem::exists(sites_root / core::SiteStore::kDatabaseName)) return std::nullopt;
    const auto sites = core::SiteStore::open(sites_root);
    const auto visit = sites->visitOfInspection(inspection.info().uuid);
    if (!visit || !visit->registered) return std::nullopt;
    SiteRegisterView view;
    if (const auto site = sites->siteById(visit->site_id)) view.site_name = site->name;
    std::unordered_map<core::Id, core::RegisterObservation> seen;
    for (const auto& o : sites->visitObservations(visit->id)) seen[o.entry_id] = o;
    for (const auto& e : sites->registerEntries(visit->site_id)) {
        // Entries this visit said nothing of (made later, or resolved before it) are not its.
        const auto it = seen.find(e.id);
        if (it == seen.end()) continue;
        RegisterMark m;
        m.entry_id = e.id;
        m.finding_id = it->second.finding_id.value_or(0);
        m.state = hazardStateOf(it->second.state, e.decision, it->second.suppressed);
        m.position = e.position;
        m.category = core::fromString<core::HazardCategory>(e.category);
        m.title = e.title;
        view.marks.push_back(std::move(m));
    }
    return view;
}

namespace {
void ring(QPainter& p, QPointF c, double r, const QColor& colour, double width, Qt::PenStyle style) {
    QPen pen(colour, width, style);
    pen.setCapStyle(Qt::FlatCap);
    p.setPen(pen);
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(c, r, r);
}
}  // namespace

void paintHazardStateMark(QPainter& p, QPointF centre, double radius, std::optional<core::HazardCategory> category,
                          HazardState s) {
    p.save();
    p.setRenderHint(QPainter::Antialiasing);
    const QColor colour = hazardStateColour(s);
    const double w = std::max(1.5, radius * 0.2);
    if (hazardStatePresent(s)) {
        paintHazardIcon(p, centre, radius, category, colour);
    } else {
        // Remembered, not seen now: a hollow mark, the icon in the state's colour on white.
        p.setPen(Qt::NoPen);
        p.setBrush(Qt::white);
        p.drawEllipse(centre, radius, radius);
        paintHazardIcon(p, centre, radius * 0.8, category, Qt::white);
        // The icon's pictogram is drawn in black on white; tint it by drawing it again in colour.
        QPainterPath clip;
        clip.addEllipse(centre, radius * 0.8, radius * 0.8);
        p.setClipPath(clip);
        p.setCompositionMode(QPainter::CompositionMode_Lighten);
        p.fillPath(clip, colour);
        p.setCompositionMode(QPainter::CompositionMode_SourceOver);
        p.setClipping(false);
    }
    switch (s) {
        case HazardState::New: ring(p, centre, radius + w, colour.darker(130), w, Qt::SolidLine); break;
        case HazardState::SeenAgain:
            ring(p, centre, radius + w * 0.8, colour.darker(140), w * 0.7, Qt::SolidLine);
            ring(p, centre, radius + w * 2.2, colour.darker(140), w * 0.7, Qt::SolidLine);
            break;
        case HazardState::NotSeen: ring(p, centre, radius, colour, w, Qt::DashLine); break;
        case HazardState::NotCovered: ring(p, centre, radius, colour, w, Qt::DotLine); break;
        case HazardState::Resolved: {
            ring(p, centre, radius, colour, w, Qt::SolidLine);
            // A tick on a green badge at the lower right.
            const QPointF b = centre + QPointF(radius * 0.75, radius * 0.75);
            const double br = radius * 0.5;
            p.setPen(QPen(Qt::white, 1.0));
            p.setBrush(colour);
            p.drawEllipse(b, br, br);
            p.setPen(QPen(Qt::white, std::max(1.4, br * 0.35), Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
            p.drawPolyline(QPolygonF{{b + QPointF(-br * 0.5, 0), b + QPointF(-br * 0.1, br * 0.4),
                                      b + QPointF(br * 0.55, -br * 0.45)}});
            break;
        }
        case HazardState::FalseAlarm:
            ring(p, centre, radius, colour, w * 0.6, Qt::SolidLine);
            p.setPen(QPen(QColor(60, 60, 60), w, Qt::SolidLine, Qt::RoundCap));
            p.drawLine(centre + QPointF(-radius * 0.8, radius * 0.8), centre + QPointF(radius * 0.8, -radius * 0.8));
            break;
    }
    p.restore();
}

}  // namespace sitewalk::gui
