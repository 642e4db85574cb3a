#include "tests/ai/fake_ollama/fake_script.hpp"

#include <cctype>
#include <stdexcept>

namespace sitewalk::test {

Behaviour behaviourFromString(const std::string& s) {
    if (s == "reply") return Behaviour::Reply;
    if (s == "error_mid_stream") return Behaviour::ErrorMidStream;
    if (s == "slow_first") return Behaviour::SlowFirst;
    if (s == "stall") return Behaviour::Stall;
    if (s == "http") return Behaviour::Http;
    if (s == "malformed") return Behaviour::Malformed;
    if (s == "drop") return Behaviour::Drop;
    if (s == "trickle") return Behaviour::Trickle;
    if (s == "huge") return Behaviour::Huge;
    if (s == "cut") return Behaviour::Cut;
    throw std::invalid_argument("unknown behaviour '" + s + "'");
}

std::vector<std::string> modelCapabilities(const std::string& name) {
    std::string n;
    for (char c : name) n += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (n.find("embed") != std::string::npos || n.find("bge-") != std::string::npos) return {"embedding"};
    std::vector<std::string> caps{"completion"};
    for (const char* v : {"gemma3", "llava", "qwen2.5vl", "qwen3-vl", "llama3.2-vision", "minicpm-v", "moondream", "bakllava", "granite3.2-vision", "mistral-small3"})
        if (n.rfind(v, 0) == 0) caps.push_back("vision");
    for (const char* t : {"deepseek-r1", "qwen3", "gpt-oss", "magistral"})
        if (n.rfind(t, 0) == 0) caps.push_back("thinking");
    if (n.rfind("llama3", 0) == 0 || n.rfind("qwen", 0) == 0) caps.push_back("tools");
    return caps;
}

std::string modelFamily(const std::string& name) {
    std::string n;
    for (char c : name) n += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (n.rfind("gemma3", 0) == 0) return "gemma3";
    if (n.rfind("nomic-bert", 0) == 0 || n.rfind("nomic-embed", 0) == 0) return "nomic-bert";
    if (n.rfind("mxbai", 0) == 0) return "bert";
    if (n.rfind("deepseek-r1", 0) == 0) return "qwen2";
    if (n.rfind("qwen3", 0) == 0) return "qwen3";
    if (n.rfind("qwen", 0) == 0) return "qwen2";
    if (n.rfind("llava", 0) == 0 || n.rfind("llama", 0) == 0) return "llama";
    return "llama";
}

int promptTokenCount(const FakeModel& model, const nlohmann::json& messages) {
    int per_image = model.image_tokens;
    if (per_image < 0) {
        const std::string family = modelFamily(model.name);
        per_image = family == "gemma3" ? 256 : model.name.rfind("llava", 0) == 0 ? 576 : 1024;
    }
    int tokens = 0;
    if (!messages.is_array()) return tokens;
    for (const auto& m : messages) {
        if (!m.is_object()) continue;
        const auto content = m.value("content", nlohmann::json());
        const std::size_t chars = content.is_string() ? content.get_ref<const std::string&>().size() : 0;
        tokens += static_cast<int>((chars + 3) / 4) + 4;
        if (m.contains("images") && m["images"].is_array()) tokens += per_image * static_cast<int>(m["images"].size());
    }
    return tokens;
}

FakeScript FakeScript::defaults() {
    FakeScript s;
    s.models = {{"gemma3:12b", "sha256:6fd036cefda5", 131072},
                {"llama3.3:latest", "sha256:a6eb4748fd29", 131072},
                {"deepseek-r1:latest", "sha256:0a8c26691023", 131072},
                {"nomic-embed-text:latest", "sha256:0a109f422b47", 2048}};
    const struct { const char* params; const char* quant; long long size; } looks[] = {
        {"12.2B", "Q4_K_M", 8149190253}, {"70.6B", "Q4_K_M", 42520413916},
        {"8.2B", "Q4_K_M", 5225376047}, {"137M", "F16", 274302450}};
    for (std::size_t i = 0; i < s.models.size(); ++i) {
        s.models[i].parameter_size = looks[i].params;
        s.models[i].quantization_level = looks[i].quant;
        s.models[i].size = looks[i].size;
    }
    return s;
}

FakeScript FakeScript::fromJson(const nlohmann::json& j) {
    FakeScript s = defaults();
    if (j.contains("models")) {
        s.models.clear();
        for (const auto& m : j["models"])
        {
            FakeModel fm{m.value("name", ""), m.value("digest", "sha256:0"), m.value("context_length", 8192)};
            fm.capabilities = m.value("capabilities", std::vector<std::string>{});
            fm.load_ms = m.value("load_ms", 0);
            fm.image_tokens = m.value("image_tokens", -1);
            s.models.push_back(std::move(fm));
        }
    }
    for (const auto& r : j.value("rules", nlohmann::json::array())) {
        FakeRule rule;
        rule.path = r.value("path", rule.path);
        rule.model = r.value("model", "");
        rule.marker = r.value("marker", "");
        rule.behaviour = behaviourFromString(r.value("behaviour", "reply"));
        rule.status = r.value("status", 500);
        rule.reply = r.value("reply", "");
        rule.thinking = r.value("thinking", "");
        rule.delay_ms = r.value("delay_ms", 0);
        rule.bytes = r.value("bytes", 0LL);
        rule.times = r.value("times", -1);
        s.rules.push_back(std::move(rule));
    }
    s.chunk_words = j.value("chunk_words", s.chunk_words);
    return s;
}

}  // namespace sitewalk::test
