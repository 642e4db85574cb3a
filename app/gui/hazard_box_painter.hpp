#pragma once
// B3's box of the hazard drawn over a frame as the console shows it (the camera panel and
// the trace): a red (unsafe) or amber (held for review) rectangle with its category in the
// interface language, scaled to the rectangle the frame is drawn in. Which frames get a box
// is core::review::hazardBox's rule, the reports' too. GUI thread.
#include <QColor>
#include <QImage>
#include <QRectF>
#include <QString>
#include <vector>

#include "core/review/hazard_box.hpp"

class QPainter;

namespace sitewalk::gui {

using core::review::BoxTone;
using core::review::HazardBox;
using core::review::hazardBox;

QColor hazardBoxColour(BoxTone tone);
// "Electrical", or "Electrical, held for review"; "Hazard" without a category. Translated.
QString hazardBoxLabel(const HazardBox& box);
// Draws the box over a frame drawn into `frame_rect` (the painter's coordinates); the line
// and the label grow with the frame, and nothing is drawn outside it. `keep_clear` are
// things already drawn over the frame that must stay readable (a panel's badges): the lines
// pass under them and the label goes where it does not cover them (above the box, inside
// its top or bottom, or below it), on top only when there is no such place.
void paintHazardBox(QPainter& painter, const QRectF& frame_rect, const HazardBox& box,
                    const std::vector<QRectF>& keep_clear = {});
// A copy of `image` with the box drawn on it at the image's own size.
QImage withHazardBox(const QImage& image, const HazardBox& box);

}  // namespace sitewalk::gui
