#pragma once
// The trace: a report line → its findings → frames → each frame's assessment → rules →
// the regulation clauses (full text) → the caption → the image. Every step carries a
// citable label (B16-3AB, see trace_labels.hpp). Selecting a step shows its full text
// and, for frame steps, the image with B3's box of the hazard. GUI thread only; data comes
// from InspectionReader.
#include <QImage>
#include <QWidget>
#include <optional>
#include <vector>

#include "app/gui/hazard_box_painter.hpp"
#include "app/gui/inspection_reader.hpp"

class QLabel;
class QSplitter;
class QTextBrowser;
class QTreeWidget;
class QTreeWidgetItem;

namespace sitewalk::gui {

class TraceImage;

class TracePanel : public QWidget {
    Q_OBJECT
public:
    explicit TracePanel(QWidget* parent = nullptr);

    // `entry_number` is the finding's 1-based place in the report (its "4.n" label).
    void showFinding(const FindingTraceResult& result, int entry_number);
    void showFrame(const FrameTraceResult& result);
    void clear();

    QTreeWidget* tree() const { return tree_; }
    // Every label shown, in tree order (for tests and copy-out).
    QStringList labels() const;
    QString detailText() const;
    // True when a frame step's image is on screen (the splitter leaves it room).
    bool showsImage() const;
    // The image as shown, box drawn, cut to where the frame is (null when none is shown).
    QImage shownImage() const;

signals:
    void frameActivated(core::Id frame_id);
    // The current step belongs to this frame (the window marks its place on the map).
    void frameShown(core::Id frame_id);

protected:
    void changeEvent(QEvent* event) override;

private:
    void addFrame(QTreeWidgetItem* parent, const core::FrameTrace& trace, const QImage& image);
    void showDetail(QTreeWidgetItem* item);
    void retranslate();

    QTreeWidget* tree_;
    QTextBrowser* detail_;
    TraceImage* image_;
    QSplitter* below_;
    bool image_placed_ = false;  // the splitter gave the image its room once
    QLabel* placeholder_;
    std::vector<QImage> images_;  // indexed by the item's image slot
    std::vector<std::optional<HazardBox>> boxes_;  // the same slots: each frame's box
    // What is shown, so a language switch can rebuild it in the new language.
    std::optional<FindingTraceResult> shown_finding_;
    std::optional<FrameTraceResult> shown_frame_;
    int shown_entry_ = 0;
};

}  // namespace sitewalk::gui
