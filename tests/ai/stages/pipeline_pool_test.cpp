// The analysis over a pool of model servers per stage (issue #25), through AnalysisSession as
// the CLI and the console run it: every frame gets its verdict when one server dies mid-run,
// each model call names the server that answered, and the start-up check asks every server.
#include <gtest/gtest.h>

#include <QTimer>
#include <map>
#include <nlohmann/json.hpp>

#include "ai/stages/analysis_session.hpp"
#include "tests/ai/fake_ollama/qt_test_support.hpp"
#include "tests/ai/stages/pipeline_fixture.hpp"

using namespace sitewalk;

namespace {

class PipelinePoolTest : public test::PipelineTest {
protected:
    // Starts `n` more fake servers (the fixture's own is the first of the list).
    void addServers(int n, test::FakeScript script = test::FakeScript::defaults()) {
        for (int i = 0; i < n; ++i) {
            auto s = std::make_unique<test::FakeOllamaServer>(script);
            ASSERT_TRUE(s->listen());
            more_.push_back(std::move(s));
        }
    }
    // Each server answers after `delay_ms`, so requests overlap and spread over the pool.
    static test::FakeRule slow(int delay_ms) {
        test::FakeRule r;
        r.behaviour = test::Behaviour::SlowFirst;
        r.delay_ms = delay_ms;
        return r;
    }
    ai::stages::SessionOptions options() const {
        ai::stages::SessionOptions o;
        o.ollama.backoff_initial_ms = 10;
        o.ollama.first_token_timeout_ms = 5000;
        o.ollama.first_load_timeout_ms = 5000;
        o.ollama.idle_timeout_ms = 1000;
        o.regulations = std::string(SITEWALK_SOURCE_DIR) + "/regulations";
        o.prompts = std::string(SITEWALK_SOURCE_DIR) + "/resources/prompts";
        o.settings.frame_selection = false;
        o.patience.probe_initial_ms = 100;
        o.patience.probe_max_ms = 400;
        o.patience.all_down_give_up_ms = 20'000;
        ai::serving::ServerList list;
        list.servers.push_back({"s0", QUrl(server_->url()), ai::ollama::Protocol::Ollama, 1});
        for (std::size_t i = 0; i < more_.size(); ++i)
            list.servers.push_back({"s" + std::to_string(i + 1), QUrl(more_[i]->url()), ai::ollama::Protocol::Ollama, 1});
        o.settings.max_frames_in_flight = static_cast<int>(list.servers.size());
        o.servers = list;
        return o;
    }
    // The endpoint each model call names, counted.
    std::map<std::string, int> servedBy() const {
        std::map<std::string, int> by;
        for (const auto& m : store_->modelCalls()) {
            const auto options = nlohmann::json::parse(m.options_json);
            ++by[options.value("endpoint", std::string("(none)"))];
        }
        return by;
    }
    static std::string shown(const test::FakeOllamaServer& s) {
        return ai::ollama::displayEndpoint(QUrl(s.url())).toStdString();
    }
    std::vector<std::unique_ptr<test::FakeOllamaServer>> more_;
};

TEST_F(PipelinePoolTest, every_frame_gets_its_verdict_when_one_server_dies_mid_run) {
    addServers(2);
    for (auto* s : {server_.get(), more_[0].get(), more_[1].get()}) s->addRule(slow(60));
    const test::Scene scenes[] = {test::Scene::Clear, test::Scene::Debris, test::Scene::Cord, test::Scene::Ladder};
    std::vector<core::Id> frames;
    for (int i = 0; i < 12; ++i) frames.push_back(addFrame(scenes[i % 4], i, i));
    const std::string dead = shown(*more_[1]);

    ai::stages::AnalysisSession session(*store_, options());
    int done = 0;
    QObject context;
    QObject::connect(&session.pipeline(), &ai::stages::AnalysisPipeline::frameDone, &context, [&] {
        // A third of the way in, the third server goes away with its requests in flight.
        if (++done == 4) QTimer::singleShot(0, &context, [this] { more_[1].reset(); });
    });
    const auto outcome = session.runAll();
    ASSERT_TRUE(outcome.ok) << outcome.message.toStdString();
    EXPECT_EQ(more_[1], nullptr) << "the server was not stopped during the run";
    EXPECT_EQ(outcome.stats.frames_analysed, 12);
    EXPECT_EQ(outcome.stats.frames_failed, 0);
    for (const core::Id id : frames) {
        const auto a = store_->latestAssessment(id);
        ASSERT_TRUE(a) << "frame " << id << " has no verdict";
        EXPECT_EQ(a->status, core::AssessmentStatus::Ok) << "frame " << id << ": " << a->reason;
    }
    const auto by = servedBy();
    EXPECT_EQ(by.count("(none)"), 0u) << "a model call does not name its server";
    EXPECT_GT(by.count(shown(*server_)) ? by.at(shown(*server_)) : 0, 0);
    EXPECT_GT(by.count(shown(*more_[0])) ? by.at(shown(*more_[0])) : 0, 0);
    EXPECT_GT(by.count(dead) ? by.at(dead) : 0, 0) << "the server that died answered nothing before";
    EXPECT_TRUE(store_->latestReport().has_value());
}

TEST_F(PipelinePoolTest, a_server_without_a_stage_model_is_named_before_any_frame_is_sent) {
    test::FakeScript partial = test::FakeScript::defaults();
    std::erase_if(partial.models, [](const test::FakeModel& m) { return m.name == "deepseek-r1:latest"; });
    addServers(1, partial);
    addFrame(test::Scene::Debris, 0.0, 1);
    ai::stages::AnalysisSession session(*store_, options());
    const auto outcome = session.runAll();
    EXPECT_FALSE(outcome.ok);
    const std::string m = outcome.message.toStdString();
    EXPECT_NE(m.find("On " + shown(*more_[0]) + ": "), std::string::npos) << m;
    EXPECT_NE(m.find("deepseek-r1"), std::string::npos) << m;
    EXPECT_EQ(m.find("On " + shown(*server_)), std::string::npos) << m;
    EXPECT_EQ(server_->count("/api/chat") + more_[0]->count("/api/chat"), 0);
}

TEST_F(PipelinePoolTest, each_stage_uses_the_servers_the_file_names_for_it) {
    addServers(1);
    addFrame(test::Scene::Debris, 0.0, 1);
    addFrame(test::Scene::Clear, 1.0, 2);
    auto o = options();
    o.servers->stages[core::ModelStage::Caption] = {"s1"};
    o.servers->stages[core::ModelStage::Report] = {"s1"};
    o.servers->stages[core::ModelStage::Rules] = {"s0"};
    o.servers->stages[core::ModelStage::Assessment] = {"s0"};
    ai::stages::AnalysisSession session(*store_, o);
    const auto outcome = session.runAll();
    ASSERT_TRUE(outcome.ok) << outcome.message.toStdString();
    int report_calls = 0;
    for (const auto& m : store_->modelCalls()) {
        const std::string endpoint = nlohmann::json::parse(m.options_json).value("endpoint", "");
        const bool second = m.stage == core::ModelStage::Caption || m.stage == core::ModelStage::Report;
        report_calls += m.stage == core::ModelStage::Report;
        EXPECT_EQ(endpoint, shown(second ? *more_[0] : *server_)) << core::toString(m.stage);
    }
    EXPECT_GT(report_calls, 0);
    EXPECT_EQ(session.pools().pools().size(), 2u);
}

}  // namespace
