#pragma once
// What the fake Ollama server answers: installed models and scripted rules. A request
// takes the first rule that matches its path, model and prompt marker and still has uses
// left; with none, the server gives its default, plausible reply (fake_replies.hpp).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sitewalk::test {

enum class Behaviour {
    Reply,           // stream (or send) `reply` as the assistant's content
    ErrorMidStream,  // a few content lines, then {"error": ...} with HTTP 200
    SlowFirst,       // wait delay_ms before the first byte, then reply
    Stall,           // send the headers and one line, then nothing
    Http,            // HTTP `status` with {"error": reply}
    Malformed,       // a line that is not JSON
    Drop,            // close the connection without a reply
    Trickle,         // the headers, then one byte of a reply that never ends every delay_ms
    Huge,            // a well-formed reply of `bytes` bytes
    Cut,             // the headers and one line, then the connection closes (a crash mid-reply)
};

struct FakeRule {
    std::string path = "/api/chat";
    std::string model;      // empty: any model
    std::string marker;     // empty: any prompt; else a substring of the messages' text
    Behaviour behaviour = Behaviour::Reply;
    int status = 500;
    std::string reply;      // empty with Reply: the default reply for the prompt (made to fit a
                            // `format` schema); a scripted reply is sent as written
    std::string thinking;   // sent as message.thinking (reasoning models)
    int delay_ms = 0;
    long long bytes = 0;    // Huge: the size of the reply
    int times = -1;         // uses left, -1 = unlimited
};

// An installed model as /api/tags and /api/show describe it. Capabilities left empty are
// taken from the name, as the real models have them (modelCapabilities()).
struct FakeModel {
    std::string name;
    std::string digest;
    int context_length = 8192;
    std::vector<std::string> capabilities{};   // completion | vision | thinking | embedding | tools
    std::string family{};                    // empty: from the name
    std::string parameter_size = "7B";
    std::string quantization_level = "Q4_K_M";
    long long size = 4'000'000'000;
    int load_ms = 0;                         // the first request to the model waits this long (loading)
    int image_tokens = -1;                   // each image's share of prompt_eval_count; -1: by family
};

// prompt_eval_count as a server reports it for these (Ollama-shaped) messages: about four
// characters a token, a few tokens of chat template per message, and each image's fixed
// share (gemma3 256, as its projector makes; llava 576; other vision models 1,024).
int promptTokenCount(const FakeModel& model, const nlohmann::json& messages);

// The capabilities a model of this name has in Ollama's library: embedding models ("embed"
// in the name) only embed; the rest complete, gemma3/llava/qwen2.5vl/... also see images,
// deepseek-r1/qwen3 also think.
std::vector<std::string> modelCapabilities(const std::string& name);
// The architecture Ollama reports for it (general.architecture): "gemma3", "llama", ...
std::string modelFamily(const std::string& name);

struct FakeScript {
    std::vector<FakeModel> models;
    std::vector<FakeRule> rules;
    int chunk_words = 4;    // words per streamed line

    static FakeScript defaults();  // the paper's four models plus nomic-embed-text, no rules
    // {"models":[{"name","digest","context_length","capabilities","load_ms"}], "rules":[{"path","model","marker",
    //  "behaviour":"reply|error_mid_stream|slow_first|stall|http|malformed|drop|trickle|huge|cut",
    //  "status","reply","thinking","delay_ms","bytes","times"}]}; models default to defaults().
    static FakeScript fromJson(const nlohmann::json& j);
};

Behaviour behaviourFromString(const std::string& s);

}  // namespace sitewalk::test
