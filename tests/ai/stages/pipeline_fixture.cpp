#include "tests/ai/stages/pipeline_fixture.hpp"

#include <QCoreApplication>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "ai/serving/stage_pools.hpp"
#include "tests/ai/fake_ollama/qt_test_support.hpp"

namespace sitewalk::test {

std::unique_ptr<ai::retrieval::Corpus> PipelineTest::corpus_;
std::unique_ptr<ai::retrieval::Bm25Index> PipelineTest::bm25_;
std::unique_ptr<ai::retrieval::Retriever> PipelineTest::retriever_;

void PipelineTest::SetUp() {
    ensureQtApp();
    static int counter = 0;
    dir_ = std::filesystem::temp_directory_path() /
           ("sitewalk-pipeline-" + std::to_string(QCoreApplication::applicationPid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(dir_);
    server_ = std::make_unique<FakeOllamaServer>();
    ASSERT_TRUE(server_->listen());
    ai::ollama::OllamaConfig config;
    config.endpoint = QUrl(server_->url());
    config.backoff_initial_ms = 10;
    config.first_token_timeout_ms = 5000;
    config.first_load_timeout_ms = 5000;
    config.idle_timeout_ms = 300;
    config.max_retries = 1;
    client_ = std::make_unique<ai::ollama::OllamaClient>(config);
    core::InspectionInfo info;
    info.site = "Test site";
    info.source_kind = core::SourceKind::Simulator;
    info.source = "unit";
    store_ = core::InspectionStore::create(dir_, info);
    prompts_ = std::make_unique<ai::stages::PromptLibrary>(
        ai::stages::PromptLibrary::load(std::string(SITEWALK_SOURCE_DIR) + "/resources/prompts"));
    if (!corpus_) {
        corpus_ = std::make_unique<ai::retrieval::Corpus>(
            ai::retrieval::Corpus::loadDirectory(std::string(SITEWALK_SOURCE_DIR) + "/regulations"));
        bm25_ = std::make_unique<ai::retrieval::Bm25Index>(*corpus_);
        retriever_ = std::make_unique<ai::retrieval::Retriever>(*bm25_);
    }
    adapter_ = std::make_unique<ai::stages::RegulationRetriever>(*retriever_);
}

void PipelineTest::TearDown() {
    store_.reset();
    client_.reset();
    server_.reset();
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
}

std::vector<std::uint8_t> PipelineTest::jpeg(Scene scene, int variant) {
    cv::Mat img(120, 160, CV_8UC3, cv::Scalar(128, 128, 128));
    std::mt19937 rng(static_cast<unsigned>(variant * 31 + static_cast<int>(scene)));
    for (int i = 0; i < 40; ++i) {  // some grey texture so frames differ
        const int x = static_cast<int>(rng() % 150), y = static_cast<int>(rng() % 110);
        const int g = 90 + static_cast<int>(rng() % 80);
        cv::rectangle(img, {x, y}, {x + 10, y + 10}, cv::Scalar(g, g, g), cv::FILLED);
    }
    const cv::Scalar colour = scene == Scene::Debris ? cv::Scalar(20, 40, 220)     // red-orange bricks (BGR)
                              : scene == Scene::Cord ? cv::Scalar(220, 80, 20)     // blue water
                                                     : cv::Scalar(20, 210, 230);   // yellow ladder
    if (scene != Scene::Clear) cv::rectangle(img, {40, 50}, {110, 110}, colour, cv::FILLED);
    std::vector<std::uint8_t> out;
    cv::imencode(".jpg", img, out);
    return out;
}

core::Id PipelineTest::addFrame(Scene scene, double t_s, int variant) {
    core::FrameRecord f;
    f.index = next_index_++;
    f.stamp = core::Timestamp::fromSeconds(t_s);
    f.width = 160;
    f.height = 120;
    f.source = "test";
    const auto bytes = jpeg(scene, variant);
    return store_->addFrame(f, bytes, "jpg");
}

FakeRule PipelineTest::chatRule(const std::string& marker, const std::string& reply, int times, Behaviour behaviour) {
    FakeRule r;
    r.marker = marker;
    r.reply = reply;
    r.times = times;
    r.behaviour = behaviour;
    return r;
}

RunOutcome PipelineTest::run(ai::stages::FrameFilter* filter) {
    const ai::stages::StageSettings defaults;
    return run(defaults, filter);
}

RunOutcome PipelineTest::runReportOnly(const ai::stages::StageSettings& settings) {
    return runWith(settings, nullptr, false);
}

RunOutcome PipelineTest::run(const ai::stages::StageSettings& settings, ai::stages::FrameFilter* filter) {
    return runWith(settings, filter, true);
}

RunOutcome PipelineTest::runWith(const ai::stages::StageSettings& settings, ai::stages::FrameFilter* filter,
                                 bool enqueue) {
    ai::serving::StagePools pools(client_->config());   // one server for every stage
    ai::stages::AnalysisPipeline pipeline(*store_, pools, *adapter_, *prompts_, settings);
    pipeline.setFrameFilter(filter);
    RunOutcome out;
    bool done = false;
    messages_.clear();
    QObject::connect(&pipeline, &ai::stages::AnalysisPipeline::message,
                     [&](const QString& m) { messages_.push_back(m.toStdString()); });
    QObject::connect(&pipeline, &ai::stages::AnalysisPipeline::finished, [&](bool ok, const QString& m) {
        out.ok = ok;
        out.message = m.toStdString();
        done = true;
    });
    pipeline.start();
    if (enqueue) pipeline.enqueueAll();
    pipeline.finish();
    EXPECT_TRUE(spinUntil([&] { return done; }, 60000)) << "the pipeline did not finish";
    out.frames_done = pipeline.stats().frames_done;
    last_stats_ = pipeline.stats();
    return out;
}

}  // namespace sitewalk::test
