// sitewalk-bench pipeline [--json] [--frames N] [--in-flight 1,2,4] [--model-delay-ms D]
//                         [--servers 1,2,4,8] [--server-frames 24] [--call-ms 500]
//                         [--kill-one-servers 4] [--scene A] [--walk-minutes 30]:
// our own cost per frame through B1-B3 (+B4 at the end) with model time excluded, and the
// throughput with N requests in flight, against the test-only fake Ollama server (started
// from the build tree, or given with --endpoint). Then the throughput over a pool of 1, 2, 4,
// 8 fake servers (one process each, one slot, --call-ms per call), its speed-up and our own
// CPU time per frame (the whole bench process: pipeline, pool, networking, store), and a run
// on a pool whose second server is killed a third of the way in, which must store every
// frame's verdict (exit 1 otherwise). Then B4's prompt sizes against the report
// model's context: on the scene's walk (simulated and analysed), and on that walk repeated
// for --walk-minutes (its frames and assessments copied lap after lap, B4 run again).
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QTimer>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "ai/ollama/ollama_config.hpp"
#include "ai/stages/analysis_session.hpp"
#include "bench/bench.hpp"
#include "bench/bench_text.hpp"
#include "core/store/inspection_store.hpp"
#include "runtime/headless_mission.hpp"
#include "runtime/inspection_setup.hpp"

namespace sitewalk::bench {


static QString findFakeOllama() {
    if (const QString env = qEnvironmentVariable("SITEWALK_FAKE_OLLAMA"); !env.isEmpty()) return env;
    const QDir exe(QCoreApplication::applicationDirPath());
    for (const char* rel : {"../tests/ai/fake_ollama/fake-ollama", "fake-ollama"}) {
        const QString path = exe.absoluteFilePath(QString::fromLatin1(rel));
        if (QFileInfo(path).isExecutable()) return QDir::cleanPath(path);
    }
    return {};
}

static std::vector<std::uint8_t> benchFrame(int i) {
    cv::Mat img(360, 640, CV_8UC3, cv::Scalar(120, 124, 128));
    cv::randu(img, cv::Scalar(90, 90, 90), cv::Scalar(170, 170, 170));
    cv::GaussianBlur(img, img, cv::Size(9, 9), 3);
    if (i % 3 == 1) cv::rectangle(img, {200, 150}, {420, 330}, cv::Scalar(20, 40, 220), cv::FILLED);
    if (i % 3 == 2) cv::rectangle(img, {100, 200}, {500, 300}, cv::Scalar(220, 80, 20), cv::FILLED);
    std::vector<std::uint8_t> out;
    cv::imencode(".jpg", img, out, {cv::IMWRITE_JPEG_QUALITY, 85});
    return out;
}

// Fake servers, one process each, every chat answered after `call_ms`.
class FakeFleet {
public:
    FakeFleet(const QString& exe, const QString& script) : exe_(exe), script_(script) {}
    ~FakeFleet() {
        for (auto& p : procs_)
            if (p->state() != QProcess::NotRunning) {
                p->terminate();
                p->waitForFinished(2000);
            }
    }
    // The endpoints of `n` servers (started as needed); empty when one would not start.
    std::vector<QString> take(int n) {
        while (static_cast<int>(procs_.size()) < n) {
            auto p = std::make_unique<QProcess>();
            p->start(exe_, {"--port", "0", "--script", script_});
            if (!p->waitForStarted(5000) || !p->waitForReadyRead(5000)) return {};
            urls_.push_back(QString::fromUtf8(p->readLine()).trimmed().section(' ', 2));
            procs_.push_back(std::move(p));
        }
        return {urls_.begin(), urls_.begin() + n};
    }
    void kill(int i) { procs_.at(static_cast<std::size_t>(i))->kill(); }
    // A killed server is not used again: the next take() starts a fresh one in its place.
    void forget(int i) {
        procs_.erase(procs_.begin() + i);
        urls_.erase(urls_.begin() + i);
    }

private:
    QString exe_, script_;
    std::vector<std::unique_ptr<QProcess>> procs_;
    std::vector<QString> urls_;
};

static bool writeScript(const QString& path, int delay_ms) {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly)) return false;
    f.write(QByteArray::fromStdString(nlohmann::json{{"rules", {{{"behaviour", "slow_first"}, {"delay_ms", delay_ms}}}}}.dump()));
    return true;
}

static std::unique_ptr<core::InspectionStore> benchStore(const std::filesystem::path& dir,
                                                         const std::vector<std::vector<std::uint8_t>>& images) {
    runtime::InspectionSetup setup;
    setup.kind = core::SourceKind::Import;  // synthetic frames, not a walk
    setup.site = "bench";
    auto store = runtime::createInspection(dir, setup);
    for (std::size_t i = 0; i < images.size(); ++i) {
        core::FrameRecord fr;
        fr.index = static_cast<int>(i);
        fr.stamp = core::Timestamp::fromSeconds(static_cast<double>(i));
        fr.width = 640;
        fr.height = 360;
        store->addFrame(fr, images[i], "jpg");
    }
    return store;
}

// CPU time of this whole process (the pipeline, the pool, the clients' networking and
// parsing, the store): what the frames cost us, whatever else the machine runs.
static std::int64_t processCpuNs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

struct PoolRun {
    bool ok = false;
    QString message;
    double frames_s = 0;        // from the start to the last frame's verdict (B4 not included)
    double cpu_ms = 0;          // per frame, over the same span
    double overhead_ms = 0;     // per frame, the pipeline's own wall-clock figure
    int frames = 0, verdicts = 0;
    std::map<std::string, int> calls_by_endpoint;
};

// One analysis of `images` over a pool of `urls` (one slot each), through AnalysisSession
// as the CLI's --servers runs it. With `kill_after` > 0, the second server is killed once
// that many frames are done.
static PoolRun runPool(const std::filesystem::path& dir, const std::vector<std::vector<std::uint8_t>>& images,
                       const std::vector<QString>& urls, FakeFleet* fleet, int kill_after) {
    auto store = benchStore(dir, images);
    ai::stages::SessionOptions options;
    ai::serving::ServerList list;
    for (std::size_t i = 0; i < urls.size(); ++i)
        list.servers.push_back({"fake" + std::to_string(i + 1), QUrl(urls[i]), ai::ollama::Protocol::Ollama, 1});
    options.servers = list;
    options.settings.max_frames_in_flight = static_cast<int>(urls.size());
    options.settings.frame_selection = false;
    options.patience.probe_initial_ms = 500;
    PoolRun out;
    out.frames = static_cast<int>(images.size());
    ai::stages::AnalysisSession session(*store, options);
    QElapsedTimer wall;
    int done = 0;
    std::int64_t cpu0 = 0;
    QObject context;
    QObject::connect(&session.pipeline(), &ai::stages::AnalysisPipeline::frameDone, &context, [&] {
        if (++done == out.frames) {
            out.frames_s = static_cast<double>(wall.nsecsElapsed()) / 1e9;
            out.cpu_ms = static_cast<double>(processCpuNs() - cpu0) / 1e6 / out.frames;
        }
        if (kill_after > 0 && done == kill_after) fleet->kill(1);
    });
    wall.start();
    cpu0 = processCpuNs();
    const auto outcome = session.runAll();
    out.ok = outcome.ok;
    out.message = outcome.message;
    out.overhead_ms = static_cast<double>(outcome.stats.overhead_ns) / 1e6 / std::max(1, out.frames);
    for (const auto& f : store->frames())
        if (const auto a = store->latestAssessment(f.id); a && a->status == core::AssessmentStatus::Ok) ++out.verdicts;
    for (const auto& m : store->modelCalls()) {
        const auto o = nlohmann::json::parse(m.options_json, nullptr, false);
        ++out.calls_by_endpoint[o.is_object() ? o.value("endpoint", std::string()) : std::string()];
    }
    return out;
}

// B4's figures of one analysis.
static nlohmann::json b4Figures(const std::string& run, const core::InspectionStore& store,
                                const ai::stages::PipelineStats& st, double wall_s) {
    const auto assessments = store.latestAssessments();
    double t_begin = 1e300, t_end = -1e300;
    for (const auto& f : store.frames()) {
        t_begin = std::min(t_begin, f.stamp.seconds());
        t_end = std::max(t_end, f.stamp.seconds());
    }
    return {{"run", run}, {"frames_assessed", static_cast<int>(assessments.size())},
            {"walk_minutes", assessments.empty() ? 0.0 : (t_end - t_begin) / 60.0},
            {"findings", static_cast<int>(store.findings().size())}, {"b4_calls", st.b4_calls},
            {"b4_max_prompt_tokens", st.b4_max_prompt_tokens}, {"b4_context_tokens", st.b4_context_tokens},
            {"b4_rows_thinned", st.b4_rows_thinned}, {"b4_wall_s", wall_s}};
}

// The walk in `store` repeated lap after lap until it lasts `minutes`: every frame and its
// latest assessment copied (pose, box, verdict, cited rule) with its time moved on by a lap.
static void repeatWalk(core::InspectionStore& store, double minutes) {
    const auto frames = store.frames();
    if (frames.empty()) return;
    std::map<core::Id, core::AssessmentRecord> assessment;
    for (const auto& a : store.latestAssessments()) assessment[a.frame_id] = a;
    const double lap_s = frames.back().stamp.seconds() - frames.front().stamp.seconds() + 0.5;
    int index = frames.back().index + 1;
    store.transaction([&] {
        for (int lap = 1; lap * lap_s < minutes * 60.0; ++lap) {
            for (const auto& f : frames) {
                const auto it = assessment.find(f.id);
                if (it == assessment.end()) continue;
                std::ifstream in(store.absolute(f.image_path), std::ios::binary);
                const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
                core::FrameRecord copy = f;
                copy.id = 0;
                copy.index = index++;
                copy.stamp = core::Timestamp::fromSeconds(f.stamp.seconds() + lap * lap_s);
                core::AssessmentRecord a = it->second;
                a.id = 0;
                a.frame_id = store.addFrame(copy, bytes, "jpg");
                store.addAssessment(a);
            }
        }
    });
}

// B4 only, over what the store holds.
static ai::stages::SessionOutcome reportOnly(core::InspectionStore& store, const ai::stages::SessionOptions& options) {
    ai::stages::AnalysisSession session(store, options);
    session.start();
    return session.finishAndWait();
}

int benchPipeline(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(tr("Per-frame overhead of the AI pipeline (model time excluded) and throughput."));
    p.addHelpOption();
    p.addOption({"json", tr("Print JSON.")});
    p.addOption({"frames", tr("Frames per run (default 30)."), "N", "30"});
    p.addOption({"in-flight", tr("Requests in flight to try, comma-separated (default 1,2,4)."), "LIST", "1,2,4"});
    p.addOption({"model-delay-ms", tr("Simulated model time per request on the fake server (default 40)."), "MS", "40"});
    p.addOption({"endpoint", tr("Use this running server instead of starting the fake one."), "URL"});
    p.addOption({"servers", tr("Pools of this many fake servers to try, comma-separated (default 1,2,4,8; "
                               "\"none\" skips them)."), "LIST", "1,2,4,8"});
    p.addOption({"server-frames", tr("Frames per pool run (default 24)."), "N", "24"});
    p.addOption({"call-ms", tr("Model time per call on each pooled fake server (default 500)."), "MS", "500"});
    p.addOption({"kill-one-servers", tr("Servers of the run that kills one mid-way (default 4; 0 skips it)."), "N", "4"});
    p.addOption({"scene", tr("Scene whose walk measures B4's prompts (default A; \"none\" skips the B4 figures)."), "ID", "A"});
    p.addOption({"walk-minutes", tr("That walk repeated for this long, for B4's prompts on a long walk (default 30)."), "MIN", "30"});
    if (const auto rc = readOptions(p, "pipeline", args)) return *rc;
    const int frames = std::max(1, p.value("frames").toInt());
    const int delay = std::max(0, p.value("model-delay-ms").toInt());
    const int server_frames = std::max(3, p.value("server-frames").toInt());
    const int call_ms = std::max(0, p.value("call-ms").toInt());
    const int kill_servers = std::max(0, p.value("kill-one-servers").toInt());
    std::vector<int> pool_sizes;
    if (p.value("servers") != "none")
        for (const QString& n : p.value("servers").split(',', Qt::SkipEmptyParts)) pool_sizes.push_back(std::max(1, n.toInt()));

    QTemporaryDir tmp;
    QProcess fake;
    QString endpoint = p.value("endpoint");
    if (endpoint.isEmpty()) {
        const QString exe = findFakeOllama();
        if (exe.isEmpty()) {
            std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-bench pipeline: fake-ollama not found; build it (target "
                                                       "fake-ollama), set SITEWALK_FAKE_OLLAMA, or pass --endpoint.")));
            return 1;
        }
        const QString script = tmp.filePath("script.json");
        QFile f(script);
        f.open(QIODevice::WriteOnly);
        f.write(QByteArray::fromStdString(nlohmann::json{{"rules", {{{"behaviour", "slow_first"}, {"delay_ms", delay}}}}}.dump()));
        f.close();
        fake.start(exe, {"--port", "0", "--script", script});
        if (!fake.waitForStarted(5000) || !fake.waitForReadyRead(5000)) {
            std::fprintf(stderr, "sitewalk-bench pipeline: %s\n", qPrintable(tr("could not start %1").arg(exe)));
            return 1;
        }
        endpoint = QString::fromUtf8(fake.readLine()).trimmed().section(' ', 2);
    }

    std::vector<std::vector<std::uint8_t>> images;
    for (int i = 0; i < frames; ++i) images.push_back(benchFrame(i));
    nlohmann::json runs = nlohmann::json::array();
    double best_overhead = 1e9;
    const QStringList in_flight = p.value("in-flight") == "none" ? QStringList{} : p.value("in-flight").split(',', Qt::SkipEmptyParts);
    for (const QString& n_text : in_flight) {
        const int n = std::max(1, n_text.toInt());
        const std::filesystem::path dir = tmp.filePath(QStringLiteral("run-%1").arg(n)).toStdString();
        auto store = benchStore(dir, images);
        ai::stages::SessionOptions options;
        options.ollama.endpoint = QUrl(endpoint);
        options.ollama.max_in_flight = n;
        options.settings.max_frames_in_flight = n;
        options.settings.frame_selection = false;
        ai::stages::AnalysisSession session(*store, options);
        QElapsedTimer wall;
        wall.start();
        const auto outcome = session.runAll();
        const double wall_s = static_cast<double>(wall.nsecsElapsed()) / 1e9;
        if (!outcome.ok) {
            std::fprintf(stderr, "sitewalk-bench pipeline: %s\n", qPrintable(outcome.message));
            return 1;
        }
        const double overhead = static_cast<double>(outcome.stats.overhead_ns) / 1e6 / frames;
        best_overhead = std::min(best_overhead, overhead);
        runs.push_back({{"in_flight", n}, {"wall_s", wall_s}, {"frames_per_s", frames / wall_s},
                        {"overhead_ms_per_frame", overhead}, {"model_calls", outcome.stats.model_calls}});
    }
    // Throughput over pools of fake servers with one slot each, then the kill-one run.
    nlohmann::json scaling = nlohmann::json::array();
    nlohmann::json kill_one;
    if (!pool_sizes.empty() || kill_servers > 0) {
        const QString exe = findFakeOllama();
        const QString script = tmp.filePath("pool-script.json");
        if (exe.isEmpty() || !writeScript(script, call_ms)) {
            std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-bench pipeline: fake-ollama not found; build it (target "
                                                       "fake-ollama), set SITEWALK_FAKE_OLLAMA, or pass --endpoint.")));
            return 1;
        }
        FakeFleet fleet(exe, script);
        std::vector<std::vector<std::uint8_t>> pool_images;
        for (int i = 0; i < server_frames; ++i) pool_images.push_back(benchFrame(i));
        double base_fpm = 0;
        for (const int n : pool_sizes) {
            const auto urls = fleet.take(n);
            if (urls.empty()) {
                std::fprintf(stderr, "sitewalk-bench pipeline: %s\n", qPrintable(tr("could not start %1").arg(exe)));
                return 1;
            }
            const PoolRun r = runPool(tmp.filePath(QStringLiteral("pool-%1").arg(n)).toStdString(), pool_images, urls,
                                      &fleet, 0);
            if (!r.ok || r.frames_s <= 0) {
                std::fprintf(stderr, "sitewalk-bench pipeline: %s\n", qPrintable(r.message));
                return 1;
            }
            const double fpm = r.frames / r.frames_s * 60.0;
            if (base_fpm <= 0) base_fpm = fpm;
            scaling.push_back({{"servers", n}, {"frames", r.frames}, {"frames_s", r.frames_s},
                               {"frames_per_minute", fpm}, {"speedup", fpm / base_fpm},
                               {"overhead_ms_per_frame", r.cpu_ms}, {"pipeline_wall_ms_per_frame", r.overhead_ms}});
        }
        if (kill_servers >= 2) {
            const auto urls = fleet.take(kill_servers);
            if (urls.empty()) {
                std::fprintf(stderr, "sitewalk-bench pipeline: %s\n", qPrintable(tr("could not start %1").arg(exe)));
                return 1;
            }
            const int after = std::max(1, server_frames / 3);
            const PoolRun r = runPool(tmp.filePath("pool-kill").toStdString(), pool_images, urls, &fleet, after);
            const std::string killed = ai::ollama::displayEndpoint(QUrl(urls[1])).toStdString();
            fleet.forget(1);
            const auto served = r.calls_by_endpoint.find(killed);
            kill_one = {{"servers", kill_servers}, {"frames", r.frames}, {"killed_after_frames", after},
                        {"verdicts", r.verdicts}, {"lost", r.frames - r.verdicts},
                        {"calls_by_killed_server", served == r.calls_by_endpoint.end() ? 0 : served->second},
                        {"frames_per_minute", r.frames_s > 0 ? r.frames / r.frames_s * 60.0 : 0.0},
                        {"ok", r.ok}, {"message", r.message.toStdString()}};
        }
    }
    // B4's prompts against the report model's context: the scene's walk, then that walk
    // repeated. Model time is the fake's delay on every call; it does not change the sizes.
    nlohmann::json b4 = nlohmann::json::array();
    const std::string scene = p.value("scene").toStdString();
    const double walk_minutes = std::max(0.0, p.value("walk-minutes").toDouble());
    if (scene != "none") {
        const std::filesystem::path dir = tmp.filePath("walk").toStdString();
        runtime::HeadlessMissionOptions mission;
        mission.scene = scene;
        ai::stages::SessionOptions options;
        options.ollama.endpoint = QUrl(endpoint);
        mission.analysis = options;
        try {
            runtime::HeadlessMission walk(dir, mission);
            QElapsedTimer wall;
            wall.start();
            const auto result = walk.run();
            if (!result.analysis || !result.analysis->ok) {
                std::fprintf(stderr, "sitewalk-bench pipeline: %s\n",
                             qPrintable(result.analysis ? result.analysis->message : tr("the walk was not analysed")));
                return 1;
            }
            b4.push_back(b4Figures("scene " + scene, walk.store(), result.analysis->stats,
                                   static_cast<double>(wall.nsecsElapsed()) / 1e9));
            if (walk_minutes > 0) {
                repeatWalk(walk.store(), walk_minutes);
                wall.restart();
                const auto again = reportOnly(walk.store(), options);
                if (!again.ok) {
                    std::fprintf(stderr, "sitewalk-bench pipeline: %s\n", qPrintable(again.message));
                    return 1;
                }
                char name[64];
                std::snprintf(name, sizeof name, "scene %s repeated for %g min", scene.c_str(), walk_minutes);
                b4.push_back(b4Figures(name, walk.store(), again.stats, static_cast<double>(wall.nsecsElapsed()) / 1e9));
            }
        } catch (const std::exception& e) {
            std::fprintf(stderr, "sitewalk-bench pipeline: %s\n", e.what());
            return 1;
        }
    }
    if (fake.state() != QProcess::NotRunning) {
        fake.terminate();
        fake.waitForFinished(2000);
    }
    const std::string shown_endpoint = ai::ollama::displayEndpoint(QUrl(endpoint)).toStdString();  // no password
    nlohmann::json j{{"frames", frames}, {"model_delay_ms", delay}, {"endpoint", shown_endpoint},
                     {"overhead_ms_per_frame", runs.empty() ? nlohmann::json() : nlohmann::json(best_overhead)}, {"goal_overhead_ms_per_frame", 5.0},
                     {"runs", runs}, {"b4", b4}, {"call_ms", call_ms}, {"scaling", scaling}};
    if (!kill_one.is_null()) j["kill_one"] = kill_one;
    // The headline: the longest walk measured (the last), and whether every prompt fitted.
    if (!b4.empty()) {
        const auto& last = b4.back();
        j["b4_calls"] = last["b4_calls"];
        j["b4_max_prompt_tokens"] = last["b4_max_prompt_tokens"];
        j["b4_context_tokens"] = last["b4_context_tokens"];
        bool under = true;
        for (const auto& r : b4) under = under && r["b4_max_prompt_tokens"].get<int>() < r["b4_context_tokens"].get<int>();
        j["b4_prompts_fit"] = under;
    }
    if (p.isSet("json")) {
        std::printf("%s\n", j.dump(2).c_str());
    } else {
        if (!runs.empty())
            std::printf("%s\n", qPrintable(tr("Pipeline overhead: %1 ms per frame (goal <= 5 ms), %2 frames.")
                                               .arg(best_overhead, 0, 'f', 2).arg(frames)));
        for (const auto& r : runs)
            std::printf("  in flight %d: %.1f frames/s, overhead %.2f ms/frame\n", r["in_flight"].get<int>(),
                        r["frames_per_s"].get<double>(), r["overhead_ms_per_frame"].get<double>());
        for (const auto& r : b4)
            std::printf("%s\n", qPrintable(tr("B4 on %1: %2 frames (%3 min), %4 calls, largest prompt %5 tokens of a "
                                              "%6-token context, %7 frame rows sampled out.")
                                               .arg(QString::fromStdString(r["run"].get<std::string>()))
                                               .arg(r["frames_assessed"].get<int>())
                                               .arg(r["walk_minutes"].get<double>(), 0, 'f', 1)
                                               .arg(r["b4_calls"].get<int>())
                                               .arg(r["b4_max_prompt_tokens"].get<int>())
                                               .arg(r["b4_context_tokens"].get<int>())
                                               .arg(r["b4_rows_thinned"].get<int>())));
        if (!scaling.empty())
            std::printf("%s\n", qPrintable(tr("Pool of fake servers, one slot and %1 ms per call each (goal: 4 servers "
                                              ">= 3.6x, 8 >= 7x, overhead <= 5 ms per frame):")
                                               .arg(call_ms)));
        for (const auto& r : scaling)
            std::printf("%s\n", qPrintable(tr("  %1 server(s): %2 frames per minute, %3x, our own CPU time %4 ms per frame")
                                               .arg(r["servers"].get<int>())
                                               .arg(r["frames_per_minute"].get<double>(), 0, 'f', 1)
                                               .arg(r["speedup"].get<double>(), 0, 'f', 2)
                                               .arg(r["overhead_ms_per_frame"].get<double>(), 0, 'f', 2)));
        if (!kill_one.is_null())
            std::printf("%s\n", qPrintable(tr("One of %1 servers killed after %2 frames: %3 of %4 frames have their "
                                              "verdict (%5 lost).")
                                               .arg(kill_one["servers"].get<int>())
                                               .arg(kill_one["killed_after_frames"].get<int>())
                                               .arg(kill_one["verdicts"].get<int>())
                                               .arg(kill_one["frames"].get<int>())
                                               .arg(kill_one["lost"].get<int>())));
    }
    if (!kill_one.is_null() && kill_one["lost"].get<int>() != 0) {
        std::fprintf(stderr, "sitewalk-bench pipeline: %s\n",
                     qPrintable(tr("frames lost when a server died: %1").arg(QString::fromStdString(kill_one["message"].get<std::string>()))));
        return 1;
    }
    return 0;
}

}  // namespace sitewalk::bench
