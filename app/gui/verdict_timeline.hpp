#pragma once
// The verdict timeline: one cell per frame (pending, safe, unsafe shaded by severity,
// failed). Zoom with Ctrl+wheel or +/-, scroll with the wheel or the bar; hover shows the
// time and reason; a click (or Left/Right keys) selects a frame. Only visible cells are
// painted, and zoomed far out each pixel column shows its worst frame, so 10,000 frames
// stay smooth. GUI thread only.
#include <QScrollBar>
#include <QWidget>
#include <unordered_map>
#include <vector>

#include "app/gui/verdict.hpp"

namespace sitewalk::gui {

class VerdictTimeline : public QWidget {
    Q_OBJECT
public:
    explicit VerdictTimeline(QWidget* parent = nullptr);

    void setFrames(std::vector<FrameVerdict> frames);
    // Adds the frame, or replaces the one with the same frame_id.
    void upsertFrame(const FrameVerdict& frame);
    const std::vector<FrameVerdict>& frames() const { return frames_; }

    double cellWidth() const { return cell_width_; }
    void setCellWidth(double px);   // zoom: 0.02 .. 48 px per frame
    void zoomToFit();
    int scrollOffset() const { return scroll_->value(); }
    void setScrollOffset(int px) { scroll_->setValue(px); }
    void selectFrame(core::Id frame_id, bool emit_signal = false);
    core::Id selectedFrame() const { return selected_; }

    // Which frame is under x (widget coordinates), or -1.
    int positionAt(int x) const;
    // The first and last positions painted by the last paint (for tests), -1 before.
    std::pair<int, int> lastPaintedRange() const { return painted_; }

    static QColor colourFor(const FrameVerdict& f);
    QSize sizeHint() const override { return {600, 70}; }
    QSize minimumSizeHint() const override { return {120, 48}; }

signals:
    void frameSelected(core::Id frame_id);

protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    bool event(QEvent* event) override;

private:
    void updateStrip();
    void updateScrollRange();
    int stripHeight() const;
    void ensureVisible(int position);

    std::vector<FrameVerdict> frames_;
    std::unordered_map<core::Id, int> position_of_;
    QScrollBar* scroll_;
    double cell_width_ = 8;
    core::Id selected_ = 0;
    bool fit_ = true;
    std::pair<int, int> painted_{-1, -1};
};

}  // namespace sitewalk::gui
