#include "app/gui/hazard_box_painter.hpp"

#include <QCoreApplication>
#include <QFontMetricsF>
#include <QPainter>
#include <QRegion>
#include <algorithm>
#include <cmath>
#include <optional>

#include "app/gui/review/finding_editor.hpp"

namespace sitewalk::gui {

QColor hazardBoxColour(BoxTone tone) {
    const auto c = core::review::boxColour(tone);
    return {c.r, c.g, c.b};
}

QString hazardBoxLabel(const HazardBox& box) {
    const QString what = box.category ? FindingEditor::categoryName(*box.category)
                                      : QCoreApplication::translate("sitewalk::gui::HazardBox", "Hazard");
    return box.tone == BoxTone::Held
               ? QCoreApplication::translate("sitewalk::gui::HazardBox", "%1, held for review").arg(what)
               : what;
}

void paintHazardBox(QPainter& p, const QRectF& frame, const HazardBox& hb, const std::vector<QRectF>& keep_clear) {
    if (frame.isEmpty()) return;
    const QRectF r(frame.left() + hb.box.x0 * frame.width(), frame.top() + hb.box.y0 * frame.height(),
                   hb.box.width() * frame.width(), hb.box.height() * frame.height());
    const double side = std::min(frame.width(), frame.height());
    const double line = std::clamp(std::round(side / 100), 3.0, 8.0);
    const QColor colour = hazardBoxColour(hb.tone);
    p.save();
    QRegion clip(frame.toAlignedRect());
    for (const QRectF& c : keep_clear) clip -= QRegion(c.toAlignedRect());
    p.setClipRegion(clip);
    p.setRenderHint(QPainter::Antialiasing, false);  // crisp edges: the box must read at a glance
    p.setBrush(Qt::NoBrush);
    // A dark rim under the colour keeps the box visible on a red or yellow scene.
    p.setPen(QPen(QColor(0, 0, 0, 150), line + 2, Qt::SolidLine, Qt::SquareCap, Qt::MiterJoin));
    p.drawRect(r);
    p.setPen(QPen(colour, line, Qt::SolidLine, Qt::SquareCap, Qt::MiterJoin));
    p.drawRect(r);

    QFont f = p.font();
    f.setBold(true);
    f.setPixelSize(static_cast<int>(std::clamp(frame.height() / 22, 10.0, 18.0)));
    p.setFont(f);
    const QFontMetricsF fm(f);
    const double pad = std::max(2.0, f.pixelSize() / 5.0);
    const QString text = fm.elidedText(hazardBoxLabel(hb), Qt::ElideRight, frame.width() - 2 * pad - line);
    const QSizeF tag(fm.horizontalAdvance(text) + 2 * pad, fm.height() + pad);
    // Above the box's top line, inside under it, inside above the bottom line, or below it,
    // at the box's left end or else its right: the first place that fits in the frame and
    // covers nothing in keep_clear.
    const auto inFrame = [&](double x) { return std::clamp(x, frame.left(), std::max(frame.left(), frame.right() - tag.width())); };
    const double left = inFrame(r.left() - line / 2), right = inFrame(r.right() + line / 2 - tag.width());
    const double outer_top = r.top() - line / 2, inner_top = r.top() + line / 2;
    const double inner_bottom = r.bottom() - line / 2, outer_bottom = r.bottom() + line / 2;
    std::optional<QRectF> chosen, first_fit;
    for (const double y : {outer_top - tag.height(), inner_top, inner_bottom - tag.height(), outer_bottom}) {
        if (y < frame.top() - 0.5 || y + tag.height() > frame.bottom() + 0.5) continue;
        for (const double x : {left, right}) {
            const QRectF candidate(QPointF(x, y), tag);
            if (!first_fit) first_fit = candidate;
            if (std::none_of(keep_clear.begin(), keep_clear.end(), [&](const QRectF& c) { return c.intersects(candidate); })) {
                chosen = candidate;
                break;
            }
        }
        if (chosen) break;
    }
    const QRectF tag_rect = chosen ? *chosen : first_fit ? *first_fit : QRectF(QPointF(left, frame.top()), tag);
    p.setClipRect(frame);
    p.fillRect(tag_rect, colour);
    const auto t = core::review::boxTextColour(hb.tone);
    p.setPen(QColor(t.r, t.g, t.b));
    p.setRenderHint(QPainter::TextAntialiasing, true);
    p.drawText(tag_rect, Qt::AlignCenter, text);
    p.restore();
}

QImage withHazardBox(const QImage& image, const HazardBox& box) {
    if (image.isNull()) return image;
    QImage out = image.convertToFormat(QImage::Format_ARGB32_Premultiplied);
    QPainter p(&out);
    paintHazardBox(p, QRectF(out.rect()), box);
    return out;
}

}  // namespace sitewalk::gui
