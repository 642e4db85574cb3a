// sitewalk-cli analyze VIDEO --out DIR [--fps 1] [--endpoint URL] [--models ...]: frames
// sampled from a video file, then the four AI stages on a local Ollama server, then the
// report. Running it again on the same DIR reuses every unchanged result.
#include <QCommandLineParser>
#include <QCoreApplication>
#include <cstdio>
#include <fstream>

#include "ai/ollama/ollama_config.hpp"
#include "runtime/video_file_source.hpp"
#include "app/cli/cli_text.hpp"
#include "app/cli/analysis_options.hpp"
#include "app/cli/command.hpp"
#include "app/cli/option_values.hpp"
#include "runtime/inspection_setup.hpp"
#include "core/store/inspection_store.hpp"

namespace sitewalk::cli {


static void say(const QString& line) {
    std::printf("%s\n", qPrintable(line));
    std::fflush(stdout);
}

int runAnalyze(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(tr("Analyse a site video: frames, captions, rules, assessments and a report."));
    p.addHelpOption();
    p.addPositionalArgument("VIDEO", tr("The video file (any format OpenCV reads, e.g. MP4)."));
    p.addOption({"out", tr("The inspection folder to create (or to continue)."), "DIR"});
    p.addOption({"fps", tr("Frames per second of video to analyse (default 1)."), "FPS", "1"});
    addAnalysisOptions(p);
    p.process(QStringList{"sitewalk-cli analyze"} + args);

    if (p.positionalArguments().size() != 1 || !p.isSet("out")) {
        std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli analyze: give one video and --out DIR. See --help.")));
        return 2;
    }
    const std::optional<double> fps_value = numberWithin(p.value("fps"), 0, 30);
    const double fps = fps_value.value_or(0);
    if (fps <= 0) {
        std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli analyze: --fps takes a rate above 0 and up to 30.")));
        return 2;
    }
    ai::stages::SessionOptions options;
    if (const auto error = readAnalysisOptions(p, options)) {
        std::fprintf(stderr, "sitewalk-cli analyze: %s\n", qPrintable(*error));
        return 2;
    }
    if (const auto warning = ai::ollama::endpointWarning(options.ollama.endpoint))
        std::fprintf(stderr, "%s %s\n", qPrintable(tr("Warning:")), qPrintable(*warning));

    const std::filesystem::path video = p.positionalArguments()[0].toStdString();
    const std::filesystem::path out = p.value("out").toStdString();
    try {
        std::unique_ptr<core::InspectionStore> store;
        if (core::InspectionStore::isInspection(out)) {
            store = core::InspectionStore::open(out);
            say(tr("Continuing inspection %1 (%2 frames already there).")
                    .arg(QString::fromStdString(out.string())).arg(store->frameCount()));
        } else {
            const ai::video::VideoInfo info = ai::video::probeVideo(video);
            say(tr("Video: %1 x %2, %3 s at %4 fps.").arg(info.width).arg(info.height)
                    .arg(info.duration_s, 0, 'f', 1).arg(info.fps, 0, 'f', 1));
            runtime::InspectionSetup setup = runtime::videoInspectionSetup(video);
            setup.settings = options.settings.toJson();
            store = runtime::createInspection(out, setup);
            ai::video::ExtractOptions ex;
            ex.fps = fps;
            const auto result = runtime::recordVideo(video, *store, ex, [](int done, int total) {
                std::printf("\r%s", qPrintable(tr("Extracting frames: %1/%2").arg(done).arg(total)));
                std::fflush(stdout);
                return true;
            });
            std::printf("\n");
            if (result.truncated)
                say(tr("Warning: the video ends early (truncated or damaged); %1 frame(s) were read.")
                        .arg(result.frames_written));
        }
        ai::stages::AnalysisSession session(*store, options);
        const auto outcome = session.runAll(say);
        say(outcome.message);
        const auto s = outcome.stats;
        say(tr("Frames: %1 analysed, %2 skipped as near-duplicates, %3 unsafe, %4 failed; %5 model calls, %6 reused.")
                .arg(s.frames_analysed).arg(s.frames_skipped).arg(s.frames_unsafe)
                .arg(s.frames_failed).arg(s.model_calls).arg(s.cached_artifacts));
        if (s.frames_interrupted > 0)
            say(tr("Frames interrupted before their answer: %1; run the analysis again to finish them.")
                    .arg(s.frames_interrupted));
        if (const auto report = store->latestReport()) {
            const auto path = store->dir() / "exports" / (std::string("report_") + core::toString(report->format) + ".md");
            std::filesystem::create_directories(path.parent_path());
            std::ofstream(path) << report->rendered_text;
            if (s.frames_failed > 0 && s.frames_analysed == 0)
                say(tr("Report saying the analysis failed: %1").arg(QString::fromStdString(path.string())));
            else
                say(tr("Report (%1 findings): %2").arg(store->findings(report->id).size())
                        .arg(QString::fromStdString(path.string())));
        }
        return outcome.ok ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "sitewalk-cli analyze: %s\n", e.what());
        return 1;
    }
}

}  // namespace sitewalk::cli
