#pragma once
// The camera: the live feed or a recorded frame, with the frame's verdict and severity
// drawn over it (a coloured border and a badge) and, for a stored frame, B3's box of the
// hazard (hazard_box_painter.hpp). GUI thread only.
#include <QImage>
#include <QWidget>
#include <optional>

#include "app/gui/hazard_box_painter.hpp"
#include "app/gui/verdict.hpp"

namespace sitewalk::gui {

class CameraPanel : public QWidget {
    Q_OBJECT
public:
    explicit CameraPanel(QWidget* parent = nullptr);

    // `live` marks a frame straight from the robot (not yet assessed: shows "live"); `box`
    // is the stored assessment's box of the hazard (hazardBox() of the frame's trace).
    void showFrame(const QImage& image, const FrameVerdict& verdict, bool live = false,
                   const std::optional<HazardBox>& box = std::nullopt);
    void clearFrame();
    // The newest verdict of the live analysis, drawn over the live feed (its own badge, the
    // border in its colour and its reason) until the next one; cleared with clearFrame().
    void setLiveVerdict(const FrameVerdict& verdict);
    const FrameVerdict& liveVerdict() const { return live_verdict_; }
    const FrameVerdict& verdict() const { return verdict_; }
    const std::optional<HazardBox>& hazardBox() const { return box_; }
    // Where the frame is drawn in the widget (empty without one).
    QRect frameRect() const;
    bool hasImage() const { return !image_.isNull(); }

    QSize sizeHint() const override { return {480, 360}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    QImage image_;
    FrameVerdict verdict_, live_verdict_;
    std::optional<HazardBox> box_;
    bool live_ = false;
};

}  // namespace sitewalk::gui
