// Prompts that fit: B4 over a synthetic 30-minute walk of 2,000 assessed frames stays under
// the report model's context in every call; replies cut short are asked again or written by
// SiteWalk; a prompt too long for its model is never sent.
#include <algorithm>

#include "tests/ai/fake_ollama/qt_test_support.hpp"
#include "tests/ai/stages/pipeline_fixture.hpp"

using namespace sitewalk;
using namespace sitewalk::test;

namespace {

// A walk along one route of 200 frames, repeated: each lap sees an extension cord in water
// (frames 20-119 of the lap, a hazard instance per lap), a ladder (150-153) and, every
// fifth frame of the whole walk, debris along the route: one instance that lasts the walk.
// Every frame is assessed (B1-B3 as if done); only B4 is left to run.
struct SyntheticWalk {
    int frames = 0, unsafe = 0;
};

SyntheticWalk synthesiseWalk(core::InspectionStore& store, int frames, double duration_s) {
    const std::vector<std::uint8_t> bytes(64, 0x7f);  // the report stage never reads the image
    store.upsertClause({"1926.405(a)(2)", "1926.405", "Wiring methods", "Flexible cords shall be protected."});
    store.upsertClause({"1926.25(a)", "1926.25", "Housekeeping", "Debris shall be kept cleared from work areas."});
    store.upsertClause({"1926.1053(b)(6)", "1926.1053", "Ladders", "Ladders shall be secured."});
    store.upsertClause({"1926.20(b)(1)", "1926.20", "General", "Accident prevention programs."});
    SyntheticWalk out;
    store.transaction([&] {
        std::vector<core::Id> ids;
        for (int i = 0; i < frames; ++i) {
            core::FrameRecord f;
            f.index = i;
            f.stamp = core::Timestamp::fromSeconds(i * duration_s / frames);
            f.width = 160;
            f.height = 120;
            f.source = "synthetic";
            ids.push_back(store.addFrame(f, bytes, "jpg"));
        }
        core::RuleSetRecord set;
        set.frame_id = ids.front();
        set.rules = {{0, core::SafetyLabel::Safe, 1, "Walkways stay clear.", "No loose material on the walkway.", {"1926.20(b)(1)"}, ""},
                     {0, core::SafetyLabel::Unsafe, 1, "Cords stay dry.", "A cord in standing water is unsafe.", {"1926.405(a)(2)"}, ""},
                     {0, core::SafetyLabel::Unsafe, 2, "Walkways are kept clear.", "Debris on the walkway is unsafe.", {"1926.25(a)"}, ""},
                     {0, core::SafetyLabel::Unsafe, 3, "Ladders are secured.", "An unsecured ladder is unsafe.", {"1926.1053(b)(6)"}, ""}};
        const core::Id set_id = store.addRuleSet(set);
        const auto rules = store.latestRuleSet(ids.front())->rules;
        for (int i = 0; i < frames; ++i) {
            const int lap = i / 200, k = i % 200;
            core::AssessmentRecord a;
            a.frame_id = ids[static_cast<std::size_t>(i)];
            a.rule_set_id = set_id;
            a.status = core::AssessmentStatus::Ok;
            const auto unsafe = [&](core::HazardCategory c, int rule, int severity, const std::string& reason) {
                a.category = c;
                a.severity = severity;
                a.label = core::SafetyLabel::Unsafe;
                a.cited_rule_id = rules[static_cast<std::size_t>(rule)].id;
                a.reason = reason;
                ++out.unsafe;
            };
            if (k >= 150 && k < 154) {
                unsafe(core::HazardCategory::Falls, 3, 4, "A portable ladder leans on the scaffold of bay " + std::to_string(lap) +
                                                              " with its base not secured and its top not tied off.");
            } else if (i % 5 == 0) {
                unsafe(core::HazardCategory::Housekeeping, 2, 4, "Loose bricks and offcuts lie across the walkway " +
                                                                     std::to_string(k % 7) + " m past the column line.");
            } else if (k >= 20 && k < 120) {
                unsafe(core::HazardCategory::Electrical, 1, k == 60 ? 5 : 4,
                       "An extension cord runs through a puddle of standing water by column " + std::to_string(k % 9) +
                           "; no GFCI is visible at the outlet.");
            } else {
                a.category = core::HazardCategory::Other;
                a.severity = 1;
                a.label = core::SafetyLabel::Safe;
                a.cited_rule_id = rules[0].id;
                a.reason = "The walkway is clear and no hazard is visible.";
            }
            store.addAssessment(a);
        }
    });
    out.frames = frames;
    return out;
}

}  // namespace

TEST_F(PipelineTest, every_b4_prompt_of_a_2000_frame_walk_fits_the_report_models_context) {
    const SyntheticWalk walk = synthesiseWalk(*store_, 2000, 1800.0);
    const RunOutcome r = runReportOnly();
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_EQ(server_->chatCount("[template b1_"), 0);   // only B4 had anything to do

    const ai::stages::StageSettings settings;
    const auto findings = store_->findings();
    // 10 laps x (cord, ladder) + the debris along the whole walk.
    EXPECT_EQ(findings.size(), 21u);
    EXPECT_EQ(server_->chatCount("[template b4_finding_formal"), 21);
    EXPECT_EQ(server_->chatCount("[template b4_report_formal"), 1);
    const auto debris = std::find_if(findings.begin(), findings.end(), [](auto& f) { return f.category == "housekeeping"; });
    ASSERT_NE(debris, findings.end());
    // Every fifth frame but the ladder's first of each lap: the finding keeps all its frames, the prompt a sample.
    EXPECT_EQ(debris->frame_ids.size(), 390u);
    EXPECT_TRUE(debris->flags.find("added by SiteWalk") == std::string::npos) << debris->flags;

    // Every B4 request, counted as a quarter of its body's bytes (more than any server counts:
    // the JSON around the text is not prompt), leaves room for its num_predict within the context.
    int b4 = 0;
    for (const auto& req : server_->requests()) {
        if (req.path != "/api/chat" || req.body.dump().find("[template b4_") == std::string::npos) continue;
        ++b4;
        const int prompt_tokens = static_cast<int>(req.body.dump().size() / 4);
        const int predict = req.body["options"].value("num_predict", 0);
        EXPECT_LE(prompt_tokens + predict, settings.report_num_ctx) << req.body.dump().substr(0, 200);
    }
    EXPECT_EQ(b4, 22);
    EXPECT_EQ(last_stats_.b4_calls, 22);
    EXPECT_EQ(last_stats_.b4_context_tokens, settings.report_num_ctx);
    EXPECT_GT(last_stats_.b4_max_prompt_tokens, 1000);
    EXPECT_LE(last_stats_.b4_max_prompt_tokens + settings.report_num_predict, last_stats_.b4_context_tokens);
    EXPECT_GT(last_stats_.b4_rows_thinned, 0);   // the 400-frame hazard was sampled
    EXPECT_EQ(last_stats_.prompts_refused, 0);
    EXPECT_EQ(last_stats_.prompts_over_estimate, 0);   // no prompt measured more than its estimate

    const std::string text = store_->latestReport()->rendered_text;
    EXPECT_NE(text.find("## Summary"), std::string::npos);
    EXPECT_NE(text.find("Frames assessed: 2000 (unsafe " + std::to_string(walk.unsafe) + ", analysis failed 0)"),
              std::string::npos) << text.substr(0, 400);
}

TEST_F(PipelineTest, a_reply_cut_short_is_asked_again_with_more_room) {
    addFrame(Scene::Cord, 0.0, 1);
    rule(chatRule("[template b4_finding", R"J({"title": "Extension cord in wa)J", 1));
    const RunOutcome r = run();
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_EQ(last_stats_.replies_cut, 1);
    std::vector<int> predict;
    for (const auto& req : server_->requests())
        if (req.path == "/api/chat" && req.body.dump().find("[template b4_finding") != std::string::npos)
            predict.push_back(req.body["options"].value("num_predict", 0));
    ASSERT_EQ(predict.size(), 2u);
    EXPECT_EQ(predict[0], ai::stages::StageSettings().report_num_predict);
    EXPECT_GT(predict[1], predict[0]);
    const auto findings = store_->findings();
    ASSERT_EQ(findings.size(), 1u);
    EXPECT_EQ(findings[0].flags.find("added by SiteWalk"), std::string::npos) << findings[0].flags;
    EXPECT_FALSE(findings[0].title.empty());
    EXPECT_EQ(findings[0].title.find("in wa)"), std::string::npos);
}

TEST_F(PipelineTest, a_reply_cut_however_it_is_asked_is_written_by_sitewalk_and_says_why) {
    addFrame(Scene::Cord, 0.0, 1);
    rule(chatRule("[template b4_finding", R"J({"title": "Extension cord in wa)J"));
    const RunOutcome r = run();
    ASSERT_TRUE(r.ok) << r.message;
    // Twice more, each time with twice the room to answer (as far as the context allows); a
    // hazard of one frame has no smaller input to try.
    EXPECT_EQ(server_->chatCount("[template b4_finding"), 3);
    const auto findings = store_->findings();
    ASSERT_EQ(findings.size(), 1u);
    EXPECT_NE(findings[0].flags.find("added by SiteWalk"), std::string::npos);
    EXPECT_NE(findings[0].flags.find("JSON ends early"), std::string::npos) << findings[0].flags;
    ASSERT_EQ(messages_.size(), 1u);
    EXPECT_NE(messages_[0].find("raise num_predict"), std::string::npos) << messages_[0];
}

TEST_F(PipelineTest, a_prompt_longer_than_its_models_context_is_never_sent) {
    const core::Id f = addFrame(Scene::Cord, 0.0, 1);
    FakeScript script = FakeScript::defaults();
    script.models[0].context_length = 1024;   // gemma3:12b, the captioner: no room for an image
    server_->setScript(script);
    const RunOutcome r = run();
    // Its only frame failed, so the run says the analysis failed rather than writing a report.
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find("all 1 frame(s) failed"), std::string::npos) << r.message;
    EXPECT_EQ(server_->chatCount("[template b1_caption"), 0);
    EXPECT_EQ(last_stats_.prompts_refused, 1);
    const auto a = store_->latestAssessment(f);
    ASSERT_TRUE(a);
    EXPECT_EQ(a->status, core::AssessmentStatus::Failed);
    EXPECT_NE(a->reason.find("more than model gemma3:12b has room for"), std::string::npos) << a->reason;
    EXPECT_NE(a->reason.find("its context is 1024 tokens"), std::string::npos) << a->reason;
}

// A vision model whose images take more tokens than the first estimate allows (3,000 where the
// prior is 1,024): its first call measures it, and no later call of that model is estimated
// below what the server counts.
TEST_F(PipelineTest, the_first_call_with_an_image_measures_the_models_tokens_per_image) {
    const core::Id f = addFrame(Scene::Cord, 0.0, 1);
    FakeScript script = FakeScript::defaults();
    script.models[0].image_tokens = 3000;   // gemma3:12b: B1 and B3
    server_->setScript(script);
    const RunOutcome r = run();
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_EQ(server_->chatCount("[template b1_caption"), 1);
    EXPECT_EQ(server_->chatCount("[template b3_assess"), 1);
    // The caption's call was estimated with the prior and measured more; the assessment's, on
    // the same model, was estimated with what the caption measured.
    EXPECT_EQ(last_stats_.prompts_over_estimate, 1);
    EXPECT_EQ(store_->latestAssessment(f)->status, core::AssessmentStatus::Ok);
}
