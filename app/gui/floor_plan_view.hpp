#pragma once
// The floor plan, top-down, in two modes.
// - An open inspection, as the reports draw it: the walls and fixed objects of SLAM's grid on
//   a subdued floor, the path walked, and a category icon per finding at its hazard's place
//   (numbered, a ring for the place's uncertainty). Once the inspection is a visit of a site,
//   each hazard shows its register state (hazard_state.hpp: colour and outline), and the
//   register's hazards this visit did not see are drawn hollow where they were.
// - The live mission: the map as SLAM grows it (the global costmap's walls), the robot's pose
//   and heading, the planned path and the path walked. The costmap is turned into an image on
//   the background pool (background.hpp), never on the GUI thread; pose and path updates are
//   painted at most every kLiveRepaintMs.
// Both show a legend (collapsible with a click on its title; put in a corner where it covers no
// marker and no robot, else beside the plan), a scale bar and a north arrow (the map's +y).
// The selected frame's place and the selected finding are highlighted. Clicking a marker asks
// for that finding. GUI thread only.
#include <QImage>
#include <QTimer>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "app/gui/hazard_state.hpp"
#include "core/nav/costmap.hpp"
#include "core/review/floor_plan.hpp"
#include "core/types/pose.hpp"

namespace sitewalk::gui {

class FloorPlanView : public QWidget {
    Q_OBJECT
public:
    static constexpr int kLiveRepaintMs = 100;

    explicit FloorPlanView(QWidget* parent = nullptr);
    ~FloorPlanView() override;

    // An inspection's plan (nullopt: none); leaves the live mode.
    void setPlan(std::optional<core::review::FloorPlan> plan);
    void clear() { setPlan(std::nullopt); }
    // The site register as the open inspection's visit left it (nullopt: no site, or the
    // visit is in its own frame). `finding_numbers[i]` is the marker number of
    // `register.marks[i]`'s finding (0: none of this report's).
    void setRegister(std::optional<SiteRegisterView> site_register, std::vector<int> finding_numbers);
    bool hasRegister() const { return register_.has_value(); }
    bool hasWalls() const;
    int markerCount() const { return plan_ && !live_mode_ ? static_cast<int>(plan_->markers.size()) : 0; }
    // The state shown for marker `number` (nullopt: no register state).
    std::optional<HazardState> markerState(int number) const;
    // Where a marker is drawn now (widget pixels); nullopt when it is not on the plan.
    std::optional<QPointF> markerPosition(int number) const;
    // What marker `number` covers: its icon and its number tag.
    std::optional<QRectF> markerRect(int number) const;
    // The register's hazards not seen by this visit's findings, drawn hollow (widget pixels).
    std::vector<QPointF> rememberedPositions() const;
    // Highlights finding `number` (0: none) and the place a selected frame was taken (map
    // metres; nullopt: none).
    void setSelection(int number, std::optional<QPointF> place);
    int selectedNumber() const { return selected_number_; }
    std::optional<QPointF> selectedPlace() const { return selected_place_; }
    // Where a map point is drawn now (widget pixels); nullopt without a plan.
    std::optional<QPointF> toWidget(QPointF map_xy) const;
    QSize sizeHint() const override { return {640, 480}; }

    // The legend's box now (widget pixels; empty when there is nothing to explain). Until the
    // inspector folds or unfolds it, it is open where a corner has room for it, else folded
    // to its title line.
    QRectF legendRect() const;
    bool legendCollapsed() const;
    void setLegendCollapsed(bool on);

    // The live mission. startLive() shows it (the map so far, if any); setPlan() leaves it;
    // showLive() goes back to it when it has something to show.
    void startLive();
    void stopLive();
    bool showLive();
    bool liveMode() const { return live_mode_; }
    // The global costmap (any thread may have made it; it is turned into an image off the GUI
    // thread, the newest one winning).
    void setLiveCostmap(std::shared_ptr<const core::nav::Costmap2D> costmap);
    void setLiveRobot(const core::Pose2& pose);  // also extends the walked path
    void setLivePlannedPath(std::vector<Eigen::Vector3d> path);
    bool hasLiveMap() const { return !live_image_.isNull(); }
    std::optional<core::Pose2> liveRobot() const { return live_robot_; }
    int liveWalkedPoints() const { return static_cast<int>(live_walked_.size()); }
    // Costmap images made so far (each off the GUI thread).
    int liveImagesMade() const { return live_images_; }

signals:
    void findingClicked(int number);  // the finding's number in the report (4.<number>)
    void liveMapShown();              // a new costmap image was taken in

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    // Metres in the map frame to widget pixels.
    struct Fit {
        double scale = 1, x0 = 0, y0 = 0, left = 0, bottom = 0;
        QPointF operator()(double x, double y) const { return {left + (x - x0) * scale, bottom - (y - y0) * scale}; }
    };
    struct Layout {
        Fit fit;
        QRectF legend;
        bool folded = false;
    };
    enum class Fold { Auto, Open, Folded };
    // One line of the legend: its sample (painted by `paint` in a square of `size` px) and text.
    struct LegendLine {
        int kind = 0;   // see legendLines()
        int value = 0;
        QString text;
    };
    std::vector<LegendLine> legendLines(bool folded) const;
    QSizeF legendSize(bool folded) const;
    // The legend in a free corner, if one is; nullopt when none has room for it.
    std::optional<QRectF> freeCorner(const Fit& whole, QSizeF legend) const;
    // The world box shown (metres): the plan with its markers, or the live map with the robot.
    std::optional<std::pair<QPointF, QPointF>> worldBox() const;
    std::optional<Fit> fitInto(const QRectF& room) const;
    // Where the plan and the legend go in the widget now.
    std::optional<Layout> layout() const;
    std::vector<QRectF> obstacles(const Fit& f) const;
    QRectF markerRectAt(const Fit& f, int number) const;
    void paintPlan(QPainter& p, const Fit& f);
    void paintLive(QPainter& p, const Fit& f);
    void paintLegend(QPainter& p, const QRectF& box, bool folded);
    void paintScaleAndNorth(QPainter& p, const Fit& f);
    void scheduleLiveRepaint();
    void convertNextCostmap();

    std::optional<core::review::FloorPlan> plan_;
    std::optional<SiteRegisterView> register_;
    std::vector<int> register_numbers_;
    int selected_number_ = 0;
    std::optional<QPointF> selected_place_;
    Fold fold_ = Fold::Auto;

    // Live mission.
    bool live_mode_ = false;
    QImage live_image_;                  // the costmap's walls and floor, row 0 at the top
    QRectF live_world_;                  // what the image covers, map metres (x, y, w, h)
    std::optional<core::Pose2> live_robot_;
    std::vector<Eigen::Vector3d> live_walked_, live_planned_;
    std::shared_ptr<const core::nav::Costmap2D> pending_costmap_;
    bool converting_ = false;
    int live_images_ = 0;
    QTimer live_repaint_;
};

}  // namespace sitewalk::gui
