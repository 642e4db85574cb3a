#include "review_fixture.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace sitewalk::core::review::test {

TempDir::TempDir(const std::string& name) {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("sitewalk-review-" + name + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
}

TempDir::~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
}

std::vector<std::uint8_t> makeJpeg(int width, int height, int seed) {
    cv::Mat img(height, width, CV_8UC3, cv::Scalar(40 + seed * 30 % 200, 120, 200 - seed * 20 % 150));
    cv::rectangle(img, {width / 4, height / 4}, {width / 2 + seed % 10, height * 3 / 4}, cv::Scalar(0, 200, 255), -1);
    std::vector<std::uint8_t> out;
    cv::imencode(".jpg", img, out, {cv::IMWRITE_JPEG_QUALITY, 80});
    return out;
}

Sample makeSample(const std::filesystem::path& dir, const std::string& caption_extra) {
    Sample s;
    InspectionInfo info;
    info.site = "Scene A (simulated)";
    info.source_kind = core::SourceKind::Simulator;
    info.source = "scene_a";
    info.robot = "Unitree Go2 EDU (simulated)";
    info.inspector = "Ana Ruiz";
    info.started_at = Timestamp::fromSeconds(1.7e9);
    info.settings_json = R"({"b1_model":"gemma3:12b","threshold":4})";
    s.store = InspectionStore::create(dir, info);
    auto& st = *s.store;

    st.upsertClause({"1926.1053(b)(1)", "1926.1053", "Ladders",
                     "When portable ladders are used for access to an upper landing surface, the ladder side "
                     "rails shall extend at least 3 feet (.9 m) above the upper landing surface."});
    st.upsertClause({"1926.100(a)", "1926.100", "Head protection",
                     "Employees working in areas where there is a possible danger of head injury from impact, "
                     "or from falling or flying objects, shall be protected by protective helmets."});
    st.upsertClause({"1926.25(a)", "1926.25", "Housekeeping",
                     "During the course of construction, form and scrap lumber shall be kept cleared from work areas."});

    for (int i = 0; i < 6; ++i) {
        FrameRecord f;
        f.index = i;
        f.stamp = Timestamp::fromSeconds(10.0 + 2.5 * i);
        f.width = 160;
        f.height = 120;
        Pose3 p = Pose3::Identity();
        p.translation() = Eigen::Vector3d(1.5 * i, 0.8 * i * (i % 2 ? 1 : -1), 0.3);
        p.linear() = Eigen::AngleAxisd(0.3 * i - 0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        f.pose = p;
        f.source = "sim:A";
        s.frames.push_back(st.addFrame(f, makeJpeg(160, 120, i)));
        // The simulator's truth: the true pose is off the estimated one by a few centimetres;
        // frame 4 has none (as if its truth were not known), frame 5 a label but no pose.
        if (i == 4) continue;
        FrameTruth truth;
        truth.frame_id = s.frames.back();
        truth.label = i % 2 ? SafetyLabel::Unsafe : SafetyLabel::Safe;
        if (i % 2) truth.hazards = {"ladder_1"};
        if (i != 5) {
            Pose3 t = p;
            t.translation() += Eigen::Vector3d(0.03 * i, -0.02, 0.0);
            truth.pose = t;
        }
        st.setFrameTruth(truth);
    }
    for (int i = 0; i < 6; ++i) {
        const Id fid = s.frames[static_cast<std::size_t>(i)];
        ModelCallRecord call;
        call.frame_id = fid;
        call.stage = ModelStage::Caption;
        call.model = "gemma3:12b";
        call.template_id = "b1_caption";
        call.template_version = 1;
        call.prompt_hash = "abc" + std::to_string(i);
        call.options_json = R"({"temperature":0.1})";
        call.started_at = Timestamp::fromSeconds(1.7e9 + i);
        call.duration_ms = 812.5 + i;
        call.raw_reply = "A worker on a ladder near a forklift.";
        const Id c1 = st.addModelCall(call);
        std::string caption = "Frame " + std::to_string(i) + ": a worker on an extension ladder, a hard hat on the floor.";
        if (i == 1) caption += caption_extra;
        const Id cap = st.addCaption({0, fid, caption, c1});
        const Id ret = st.addRetrieval({0, fid, cap, "ladder hard hat", RetrievalMode::Bm25,
                                        {{"1926.1053(b)(1)", 7.25}, {"1926.100(a)", 3.5}}});
        call.stage = ModelStage::Rules;
        call.model = "llama3.3";
        const Id c2 = st.addModelCall(call);
        RuleSetRecord rs;
        rs.frame_id = fid;
        rs.caption_id = cap;
        rs.retrieval_id = ret;
        rs.model_call_id = c2;
        rs.rules.push_back({0, SafetyLabel::Unsafe, 0, "Ladders must reach above the landing",
                            "side rails extend >= 0.9 m above landing", {"1926.1053(b)(1)"}, ""});
        rs.rules.push_back({0, SafetyLabel::Unsafe, 1, "Heads are protected", "hard hat worn", {"1926.100(a)"}, ""});
        const Id rsid = st.addRuleSet(rs);
        const auto stored = st.latestRuleSet(fid);
        call.stage = ModelStage::Assessment;
        call.model = "gemma3:12b";
        const Id c3 = st.addModelCall(call);
        AssessmentRecord a;
        a.frame_id = fid;
        a.rule_set_id = rsid;
        a.severity = i % 2 ? 4 : 2;
        a.label = i % 2 ? SafetyLabel::Unsafe : SafetyLabel::Safe;
        a.reason = i % 2 ? "The ladder does not extend above the landing." : "No hazard seen.";
        a.cited_rule_id = stored->rules[i % 2 ? 0 : 1].id;
        a.model_call_id = c3;
        st.addAssessment(a);
    }
    ModelCallRecord b4;
    b4.stage = ModelStage::Report;
    b4.model = "deepseek-r1";
    b4.raw_reply = "{\"findings\": []}";
    b4.thinking = "Frames 1 and 2 show the same ladder.";
    b4.started_at = Timestamp::fromSeconds(1.7e9 + 100);
    const Id c4 = st.addModelCall(b4);
    s.report = st.addReport({0, ReportFormat::Formal, "Report text", c4, Timestamp::fromSeconds(1.7e9 + 101)});

    FindingRecord ladder;
    ladder.report_id = s.report;
    ladder.title = "Ladder side rails too short (B1)";
    ladder.text = "The extension ladder does not reach 3 ft above the landing.";
    ladder.severity = 4;
    ladder.category = "falls";
    ladder.frame_ids = {s.frames[1], s.frames[2]};
    ladder.clause_ids = {"1926.1053(b)(1)"};
    s.findings.push_back(st.addFinding(ladder));
    FindingRecord ppe;
    ppe.report_id = s.report;
    ppe.title = "Hard hat not worn";
    ppe.text = "A hard hat lies on the floor; the worker on the ladder wears none.";
    ppe.severity = 3;
    ppe.category = "ppe";
    ppe.frame_ids = {s.frames[3]};
    ppe.clause_ids = {"1926.100(a)"};
    s.findings.push_back(st.addFinding(ppe));
    FindingRecord house;
    house.report_id = s.report;
    house.title = "Scrap lumber in the walkway";
    house.severity = 2;
    house.category = "housekeeping";
    house.frame_ids = {s.frames[5]};
    house.clause_ids = {"1926.25(a)"};
    s.findings.push_back(st.addFinding(house));
    return s;
}

Sample makeReportSample(const std::filesystem::path& dir, bool with_grid) {
    Sample s = makeSample(dir);
    auto& st = *s.store;
    st.upsertClause({"SITE-4(b)", "SITE-4", "Housekeeping on this site.",
                     "\xC2\xA7 SITE-4(b) Housekeeping on this site. Walkways are kept clear of scrap, cords and "
                     "material at all times; a walkway is at least 1 m wide."});
    // B3's boxes: a second assessment of each unsafe frame, as a model asked for boxes gives.
    for (std::size_t i = 1; i < s.frames.size(); i += 2) {
        auto a = *st.latestAssessment(s.frames[i]);
        a.id = 0;
        a.box = ImageBox{0.2, 0.2, 0.75, 0.85};
        a.category = i == 3 ? HazardCategory::Ppe : HazardCategory::Falls;
        st.addAssessment(a);
    }
    auto findings = st.findings();
    const auto place = [](double x, double y, double u) {
        HazardPlace p;
        p.kind = PlacementKind::Map;
        p.position = Eigen::Vector3d(x, y, 0.2);
        p.uncertainty_m = u;
        return p;
    };
    findings[0].place = place(3.0, 1.5, 0.4);
    findings[0].notes = "Foreman told on site; ladder tagged out.";
    findings[0].responsible = "J. Ortega (foreman)";
    findings[0].due_date = "2026-12-20";
    findings[0].corrective_action = "Use a ladder whose side rails reach 3 ft above the landing, tied off at the top.";
    findings[1].place = place(4.5, 2.6, 0.8);
    findings[2].clause_ids = {"1926.25(a)", "SITE-4(b)"};
    for (const auto& f : findings) st.updateFinding(f, "ana");
    st.addReport({0, ReportFormat::Formal,
                  std::string("# Safety inspection report\n\nSite: Scene A (simulated)\n\n## Summary\n\n") + kReportSummary +
                      "\n\n## Findings\n\n### 1. Ladder side rails too short (B1)\n\n- Seen in frames 1, 2\n",
                  std::nullopt, Timestamp::fromSeconds(1.7e9 + 200)});
    if (with_grid) {
        // 14 m x 11 m at 10 cm, origin (-2, -5): an outer wall 3 cells thick and a wall inside
        // (kInnerWall*), free inside, unknown nowhere. Row 0 of the image is the top (y = 6 m).
        const int w = 140, h = 110;
        std::string pgm = "P5\n# test grid\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
        for (int row = 0; row < h; ++row) {
            const int cy = h - 1 - row;
            for (int cx = 0; cx < w; ++cx) {
                const double x = -2 + (cx + 0.5) * 0.1, y = -5 + (cy + 0.5) * 0.1;
                const bool outer = cx < 3 || cy < 3 || cx >= w - 3 || cy >= h - 3;
                const bool inner = x >= kInnerWallX0 && x < kInnerWallX1 && y >= kInnerWallY0 && y < kInnerWallY1;
                pgm += static_cast<char>(outer || inner ? 0 : 254);
            }
        }
        std::filesystem::create_directories(dir / "maps");
        std::ofstream(dir / "maps" / "map.pgm", std::ios::binary) << pgm;
        std::ofstream(dir / "maps" / "map.yaml")
            << "image: map.pgm\nresolution: 0.100000\norigin: [-2.000000, -5.000000, 0.000000]\nnegate: 0\n"
               "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
        st.addMapFile({0, MapFileKind::GridPgm, "maps/map.pgm", Timestamp::fromSeconds(1.7e9 + 150)});
    }
    return s;
}

std::string readFile(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace sitewalk::core::review::test
