#include "tests/ai/fake_ollama/fake_replies.hpp"

#include <QByteArray>
#include <cmath>
#include <functional>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <regex>
#include <set>

namespace sitewalk::test {

using nlohmann::json;

namespace {

const FakeHazard kLadder{"falls", "A portable ladder leans against a machine; its base is not secured and "
                                  "its top is not tied off.", "1926.1053(b)(6)"};
const FakeHazard kDebris{"housekeeping", "Loose bricks and debris are scattered across the walkway where "
                                         "people walk.", "1926.25(a)"};
const FakeHazard kCordInWater{"electrical", "An extension cord runs through a puddle of water on the floor; no "
                                            "GFCI is visible.", "1926.405(a)(2)"};
const FakeHazard kNoHardHat{"ppe", "A worker stands near an open edge without a hard hat.", "1926.100(a)"};

// A large, strongly coloured region (the synthetic frames of the unit tests): its hue
// decides the hazard.
std::optional<FakeHazard> strongColour(const cv::Mat& img) {
    cv::Mat small, hsv;
    cv::resize(img, small, cv::Size(64, 48), 0, 0, cv::INTER_AREA);
    cv::cvtColor(small, hsv, cv::COLOR_BGR2HSV);
    int warm = 0, yellow = 0, blue = 0, green = 0;
    for (int y = 0; y < hsv.rows; ++y)
        for (int x = 0; x < hsv.cols; ++x) {
            const auto p = hsv.at<cv::Vec3b>(y, x);
            if (p[1] < 140 || p[2] < 90) continue;  // grey or dark: walls, floor, shadow
            const int h = p[0];                     // OpenCV hue is 0..179
            if (h < 12 || h >= 165) ++warm;
            else if (h < 35) ++yellow;
            else if (h < 85) ++green;
            else if (h < 130) ++blue;
        }
    const int total = hsv.rows * hsv.cols;
    const int best = std::max({warm, yellow, blue, green});
    if (best < total / 40) return std::nullopt;
    if (best == yellow) return kLadder;
    if (best == warm) return kDebris;
    if (best == blue) return kCordInWater;
    return kNoHardHat;
}

// The small cues of the simulator's scenes, which cover well under 1 % of a frame a few
// metres away: standing water (a puddle's flat slate-blue surface, hue ~105, saturation
// ~115, value ~90 under the scene's light: neither the saturated blue water jug nor a
// worker's dark trousers) in the lower part of the view, and brick-red blocks. Measured on
// scene A's route against the simulator's ground truth: water counts 35-390 px of the
// 128x72 thumbnail where a cord in water is visible (A4, A5) and 0-5 px elsewhere (once
// ~40 px just after A5 leaves the view).
std::optional<FakeHazard> sceneCue(const cv::Mat& img) {
    cv::Mat small, hsv;
    cv::resize(img, small, cv::Size(128, 72), 0, 0, cv::INTER_AREA);
    cv::cvtColor(small, hsv, cv::COLOR_BGR2HSV);
    int water = 0, brick = 0;
    for (int y = hsv.rows * 2 / 5; y < hsv.rows; ++y)  // the floor: below the horizon
        for (int x = 0; x < hsv.cols; ++x) {
            const auto p = hsv.at<cv::Vec3b>(y, x);
            const int h = p[0], s = p[1], v = p[2];
            if (h >= 98 && h <= 112 && s >= 95 && s <= 140 && v >= 75 && v <= 110) ++water;
            if (h <= 8 && s >= 160 && v >= 70 && v <= 130) ++brick;
        }
    const int total = hsv.rows * hsv.cols;
    if (water * 250 >= total) return kCordInWater;  // 0.4 % (37 px)
    if (brick * 400 >= total) return kDebris;       // 0.25 % (23 px)
    return std::nullopt;
}

}  // namespace

std::optional<FakeHazard> hazardInImage(const std::string& base64_image) {
    const QByteArray raw = QByteArray::fromBase64(QByteArray::fromStdString(base64_image));
    const cv::Mat bytes(1, static_cast<int>(raw.size()), CV_8UC1, const_cast<char*>(raw.constData()));
    const cv::Mat img = cv::imdecode(bytes, cv::IMREAD_COLOR);
    if (img.empty()) return std::nullopt;
    if (auto hazard = strongColour(img)) return hazard;
    return sceneCue(img);
}

static std::string allText(const json& messages) {
    std::string text;
    for (const auto& m : messages) text += m.value("content", std::string{}) + "\n";
    return text;
}

static std::string firstImage(const json& messages) {
    for (const auto& m : messages)
        if (m.contains("images") && m["images"].is_array() && !m["images"].empty() && m["images"][0].is_string())
            return m["images"][0].get<std::string>();
    return {};
}

static std::string dataBlock(const std::string& text, const std::string& name) {
    const std::string open = "<data name=\"" + name + "\">";
    const auto a = text.find(open);
    if (a == std::string::npos) return {};
    const auto b = text.find("</data>", a);
    return text.substr(a + open.size(), b == std::string::npos ? std::string::npos : b - a - open.size());
}

static std::vector<std::string> clauseIds(const std::string& block) {
    std::vector<std::string> ids;
    static const std::regex re("\"clause_id\"\\s*:\\s*\"([^\"]+)\"");
    for (auto it = std::sregex_iterator(block.begin(), block.end(), re); it != std::sregex_iterator(); ++it)
        ids.push_back((*it)[1]);
    return ids;
}

static FakeReply captionReply(const std::string& image) {
    const auto hazard = hazardInImage(image);
    json j{{"description", hazard ? "Indoor construction area seen from knee height. " + hazard->caption
                                  : "Indoor construction area seen from knee height. The floor is clear, "
                                    "materials are stacked along the wall and no person is visible."},
           {"sign_text", ""}};
    return {j.dump(), ""};
}

static FakeReply rulesReply(const std::string& text) {
    auto ids = clauseIds(dataBlock(text, "clauses"));
    if (ids.empty()) ids.push_back("1926.20(b)(1)");
    const std::string a = ids[0], b = ids.size() > 1 ? ids[1] : ids[0];
    json j{{"safe_rules", json::array({
                {{"principle", "Walking and working surfaces stay clear of obstructions."},
                 {"criterion", "No loose material larger than 5 cm lies within 1 m of a walkway."},
                 {"clause_ids", {a}}},
                {{"principle", "Equipment is used only as it was designed to be used."},
                 {"criterion", "Ladders stand on level, firm footing and extend 0.9 m above the landing."},
                 {"clause_ids", {b}}}})},
           {"unsafe_rules", json::array({
                {{"principle", "Hazards that can cause a fall or trip must be removed."},
                 {"criterion", "Any object or cord crossing a walkway, or a ladder that is not secured, is unsafe."},
                 {"clause_ids", {a}}},
                {{"principle", "Electrical equipment must be protected from water and damage."},
                 {"criterion", "A cord lying in standing water or without GFCI protection is unsafe."},
                 {"clause_ids", {b}}}})}};
    return {j.dump(), ""};
}

static FakeReply assessReply(const std::string& image) {
    const auto hazard = hazardInImage(image);
    json j = hazard ? json{{"severity", 4}, {"category", hazard->category}, {"rule_id", "U1"},
                           {"reason", hazard->caption}}
                    : json{{"severity", 1}, {"category", "other"}, {"rule_id", "S1"},
                           {"reason", "The walkway is clear and no hazard is visible."}};
    return {j.dump(), ""};
}

static FakeReply reportReply(const std::string& model, const std::string& text) {
    const json rows = json::parse(dataBlock(text, "assessments"), nullptr, false);
    std::map<std::string, json> groups;
    if (rows.is_array()) {
        for (const auto& r : rows) {
            if (r.value("label", "") != "unsafe") continue;
            const std::string cat = r.value("category", "other");
            json& g = groups[cat];
            if (g.is_null()) g = json{{"frames", json::array()}, {"clauses", json::array()}, {"severity", 0},
                                      {"reason", r.value("reason", "")}};
            g["frames"].push_back(r.value("frame_id", 0));
            for (const auto& c : r.value("clause_ids", json::array())) g["clauses"].push_back(c);
            g["severity"] = std::max(g["severity"].get<int>(), r.value("severity", 0));
        }
    }
    json findings = json::array();
    for (auto& [cat, g] : groups) {
        std::set<std::string> clauses;
        for (const auto& c : g["clauses"]) clauses.insert(c.get<std::string>());
        findings.push_back({{"title", "Recurring " + cat + " hazard"},
                            {"description", g["reason"]},
                            {"severity", g["severity"]},
                            {"category", cat},
                            {"frame_ids", g["frames"]},
                            {"clause_ids", std::vector<std::string>(clauses.begin(), clauses.end())},
                            {"recommendation", "Remove the hazard and brief the crew before work resumes."}});
    }
    json j{{"summary", findings.empty() ? "No unsafe condition was observed during the walk."
                                        : "The walk found " + std::to_string(findings.size()) +
                                              " recurring hazard(s) that need correction."},
           {"findings", findings}};
    const bool reasoning = model.find("deepseek-r1") != std::string::npos;
    return {(reasoning ? "<think>I group the unsafe frames by category.</think>\n" : "") + j.dump(), ""};
}

FakeReply defaultChatReply(const std::string& model, const json& messages) {
    const std::string text = allText(messages);
    if (text.find("[template b1_") != std::string::npos) return captionReply(firstImage(messages));
    if (text.find("[template b2_") != std::string::npos) return rulesReply(text);
    if (text.find("[template b3_") != std::string::npos) return assessReply(firstImage(messages));
    if (text.find("[template b4_") != std::string::npos) return reportReply(model, text);
    return {"Hello from the fake Ollama server.", ""};
}

std::vector<float> fakeEmbedding(const std::string& text, int dim) {
    std::vector<float> v(static_cast<std::size_t>(dim), 0.f);
    std::string word;
    auto add = [&] {
        if (word.empty()) return;
        v[std::hash<std::string>{}(word) % v.size()] += 1.f;
        word.clear();
    };
    for (char c : text) {
        if (std::isalnum(static_cast<unsigned char>(c))) word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        else add();
    }
    add();
    double n = 0;
    for (float x : v) n += x * x;
    if (n == 0) v[0] = 1.f;
    else for (float& x : v) x = static_cast<float>(x / std::sqrt(n));
    return v;
}

}  // namespace sitewalk::test
