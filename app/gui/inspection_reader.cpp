#include "app/gui/inspection_reader.hpp"

#include <QCoreApplication>
#include <QPointer>
#include <QThread>
#include <exception>
#include <unordered_map>

#include "app/common/user_paths.hpp"
#include "app/gui/background.hpp"
#include "core/review/report_exporters.hpp"

namespace sitewalk::gui {

InspectionReader::InspectionReader(QObject* context)
    : context_(context),
      thread_(new QThread),
      worker_(new QObject),
      store_(std::make_shared<std::unique_ptr<core::InspectionStore>>()) {
    thread_->setObjectName("sitewalk-reader");
    worker_->moveToThread(thread_);
    startBelowMain(thread_, WorkPriority::Render);
}

InspectionReader::~InspectionReader() {
    // Close the store on its own thread, then stop it.
    auto store = store_;
    QMetaObject::invokeMethod(worker_, [store] { store->reset(); }, Qt::BlockingQueuedConnection);
    thread_->quit();
    thread_->wait();
    delete worker_;
    delete thread_;
}

template <class Result>
void InspectionReader::post(std::function<Result(core::InspectionStore*)> job,
                            std::function<void(Result)> done) {
    QPointer<QObject> context(context_);
    auto store = store_;
    QMetaObject::invokeMethod(
        worker_,
        [store, job = std::move(job), done = std::move(done), context]() mutable {
            Result result = job(store->get());
            if (!context) return;
            QMetaObject::invokeMethod(
                context.data(),
                [done = std::move(done), result = std::move(result)]() mutable { done(std::move(result)); },
                Qt::QueuedConnection);
        },
        Qt::QueuedConnection);
}

InspectionSnapshot InspectionReader::readSnapshot(const core::InspectionStore& store) {
    InspectionSnapshot s;
    s.dir = store.dir();
    s.info = store.info();
    s.frames = store.frames();
    const auto assessments = store.latestAssessments();
    std::unordered_map<core::Id, const core::AssessmentRecord*> by_frame;
    for (const auto& a : assessments) by_frame[a.frame_id] = &a;
    std::unordered_map<core::Id, core::FrameSkip> skips;
    for (auto& k : store.skips()) skips.emplace(k.frame_id, std::move(k));
    const double t0 = s.frames.empty() ? 0.0 : s.frames.front().stamp.seconds();
    s.verdicts.reserve(s.frames.size());
    for (const auto& f : s.frames) {
        const auto it = by_frame.find(f.id);
        std::optional<core::AssessmentRecord> a;
        if (it != by_frame.end()) a = *it->second;
        std::optional<core::FrameSkip> skip;
        if (const auto k = skips.find(f.id); k != skips.end()) skip = k->second;
        s.verdicts.push_back(verdictFor(f, t0, a, store.override_(f.id), skip));
    }
    s.report = store.latestReport();
    s.findings = store.findings(s.report ? std::optional<core::Id>(s.report->id) : std::nullopt);
    return s;
}

QImage InspectionReader::readImage(const core::InspectionStore& store, const core::FrameRecord& frame,
                                   int max_width) {
    if (frame.image_path.empty()) return {};
    QImage image(QString::fromStdString(store.absolute(frame.image_path).string()));
    if (!image.isNull() && image.width() > max_width)
        image = image.scaledToWidth(max_width, Qt::SmoothTransformation);
    return image;
}

void InspectionReader::open(const std::filesystem::path& dir, std::function<void(InspectionSnapshot)> done) {
    auto store = store_;
    post<InspectionSnapshot>(
        [store, dir](core::InspectionStore*) {
            InspectionSnapshot s;
            s.dir = dir;
            try {
                if (!core::InspectionStore::isInspection(dir)) {
                    s.error = QCoreApplication::translate("sitewalk::gui::InspectionReader", "This folder is not a SiteWalk inspection (no inspection.sqlite). "
                                 "Choose the folder an inspection was saved in.");
                    return s;
                }
                *store = core::InspectionStore::open(dir, core::InspectionStore::Mode::ReadOnly);
                InspectionSnapshot snap = readSnapshot(**store);
                snap.map = loadSavedMap(**store);
                // The plan as the reports draw it; a plan that cannot be built leaves the
                // panel empty and the rest of the inspection open.
                try {
                    const auto full = core::review::loadSnapshot(**store);
                    const auto views = core::review::findingViews(full);
                    snap.floor_plan = core::review::buildFloorPlan(full, views);
                    for (const auto& v : views) snap.plan_finding_ids.push_back(v.finding->id);
                } catch (const std::exception&) {
                    snap.floor_plan.reset();
                }
                // The site's register, when this is a visit in the site's frame; a site store
                // that cannot be read leaves the hazards coloured as in a lone inspection.
                try {
                    snap.site_register = readSiteRegister(**store, app::defaultSitesDir().toStdString());
                } catch (const std::exception&) {
                    snap.site_register.reset();
                }
                return snap;
            } catch (const std::exception& e) {
                s.error = QCoreApplication::translate("sitewalk::gui::InspectionReader", "Could not open the inspection: %1").arg(QString::fromUtf8(e.what()));
            }
            return s;
        },
        std::move(done));
}

void InspectionReader::refresh(std::function<void(InspectionSnapshot)> done) {
    post<InspectionSnapshot>(
        [](core::InspectionStore* store) {
            InspectionSnapshot s;
            if (!store) {
                s.error = QCoreApplication::translate("sitewalk::gui::InspectionReader", "No inspection is open.");
                return s;
            }
            try {
                return readSnapshot(*store);
            } catch (const std::exception& e) {
                s.error = QCoreApplication::translate("sitewalk::gui::InspectionReader", "Could not read the inspection: %1").arg(QString::fromUtf8(e.what()));
            }
            return s;
        },
        std::move(done));
}

void InspectionReader::traceFrame(core::Id frame_id, std::function<void(FrameTraceResult)> done) {
    post<FrameTraceResult>(
        [frame_id](core::InspectionStore* store) {
            FrameTraceResult r;
            if (!store) {
                r.error = QCoreApplication::translate("sitewalk::gui::InspectionReader", "No inspection is open.");
                return r;
            }
            try {
                r.trace = store->traceFrame(frame_id);
                r.image = readImage(*store, r.trace.frame);
            } catch (const std::exception& e) {
                r.error = QCoreApplication::translate("sitewalk::gui::InspectionReader", "Could not trace the frame: %1").arg(QString::fromUtf8(e.what()));
            }
            return r;
        },
        std::move(done));
}

void InspectionReader::traceFinding(core::Id finding_id, std::function<void(FindingTraceResult)> done) {
    post<FindingTraceResult>(
        [finding_id](core::InspectionStore* store) {
            FindingTraceResult r;
            if (!store) {
                r.error = QCoreApplication::translate("sitewalk::gui::InspectionReader", "No inspection is open.");
                return r;
            }
            try {
                r.trace = store->traceFinding(finding_id);
                for (const auto& f : r.trace.frames) r.images.push_back(readImage(*store, f.frame, 640));
            } catch (const std::exception& e) {
                r.error = QCoreApplication::translate("sitewalk::gui::InspectionReader", "Could not trace the finding: %1").arg(QString::fromUtf8(e.what()));
            }
            return r;
        },
        std::move(done));
}

void InspectionReader::loadFrameImage(core::Id frame_id, std::function<void(core::Id, QImage)> done) {
    post<QImage>(
        [frame_id](core::InspectionStore* store) {
            if (!store) return QImage();
            try {
                if (auto f = store->frame(frame_id)) return readImage(*store, *f);
            } catch (const std::exception&) {
            }
            return QImage();
        },
        [frame_id, done = std::move(done)](QImage image) { done(frame_id, std::move(image)); });
}

}  // namespace sitewalk::gui
