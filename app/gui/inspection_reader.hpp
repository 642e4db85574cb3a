#pragma once
// Reads an inspection store on its own thread so the GUI never waits on SQLite or image
// decoding. Each request runs on the reader thread; its callback runs on the thread of
// `context` (the GUI thread). Results carry an error text instead of throwing.
#include <QImage>
#include <QObject>
#include <QString>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "app/gui/hazard_state.hpp"
#include "app/gui/saved_map.hpp"
#include "app/gui/verdict.hpp"
#include "core/review/floor_plan.hpp"
#include "core/store/inspection_store.hpp"

class QThread;

namespace sitewalk::gui {

struct InspectionSnapshot {
    std::filesystem::path dir;
    core::InspectionInfo info;
    std::vector<core::FrameRecord> frames;
    std::vector<FrameVerdict> verdicts;          // one per frame, frame order
    std::optional<core::ReportRecord> report;    // the newest report
    std::vector<core::FindingRecord> findings;   // of that report (all when no report)
    SavedMap map;                                // the saved SLAM map, read by open() only
    // The reports' floor plan (walls of SLAM's grid, the path, a marker per finding), read by
    // open() only; `plan_finding_ids[n - 1]` is the finding of marker n.
    std::optional<core::review::FloorPlan> floor_plan;
    std::vector<core::Id> plan_finding_ids;
    // The site register as this visit left it (open() only; nullopt: no site visit in the
    // site's frame). Read from the user's site store.
    std::optional<SiteRegisterView> site_register;
    QString error;                               // non-empty when it failed
};

struct FrameTraceResult {
    core::FrameTrace trace;
    QImage image;   // decoded frame, scaled to at most 960 px wide
    QString error;
};

struct FindingTraceResult {
    core::FindingTrace trace;
    std::vector<QImage> images;  // one per trace.frames entry
    QString error;
};

class InspectionReader {
public:
    explicit InspectionReader(QObject* context);
    ~InspectionReader();
    InspectionReader(const InspectionReader&) = delete;
    InspectionReader& operator=(const InspectionReader&) = delete;

    void open(const std::filesystem::path& dir, std::function<void(InspectionSnapshot)> done);
    void refresh(std::function<void(InspectionSnapshot)> done);  // re-reads the open one
    void traceFrame(core::Id frame_id, std::function<void(FrameTraceResult)> done);
    void traceFinding(core::Id finding_id, std::function<void(FindingTraceResult)> done);
    void loadFrameImage(core::Id frame_id, std::function<void(core::Id, QImage)> done);

    // Reader thread helpers, exposed for tests that want the synchronous form.
    static InspectionSnapshot readSnapshot(const core::InspectionStore& store);
    static QImage readImage(const core::InspectionStore& store, const core::FrameRecord& frame,
                            int max_width = 960);

private:
    template <class Result>
    void post(std::function<Result(core::InspectionStore*)> job, std::function<void(Result)> done);

    QObject* context_;
    QThread* thread_;
    QObject* worker_;                                    // lives on thread_
    std::shared_ptr<std::unique_ptr<core::InspectionStore>> store_;  // touched on thread_ only
};

}  // namespace sitewalk::gui
