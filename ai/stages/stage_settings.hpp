#pragma once
// The settings of one analysis run: models per stage, sampling options, thresholds.
// A plain value; its JSON form is stored with the inspection.
#include <nlohmann/json.hpp>
#include <string>

#include "ai/stages/reply_parsing.hpp"
#include "ai/stages/hazard_instances.hpp"
#include "ai/stages/temporal_fusion.hpp"

namespace sitewalk::ai::stages {

struct StageModels {
    std::string caption = "gemma3:12b";   // B1 (VLM)
    std::string rules = "llama3.3";       // B2 (LLM)
    std::string assess = "gemma3:12b";    // B3 (VLM)
    std::string report = "deepseek-r1";   // B4 (reasoning LLM)
};

struct StageSettings {
    StageModels models;
    double temperature = 0.1;   // low: the same frame should get the same verdict
    int seed = 42;
    int num_ctx = 8192;         // RAG prompts exceed Ollama's small default context
    int report_num_ctx = 16384;
    int num_predict = 1024;
    int report_num_predict = 4096;
    std::string keep_alive;     // empty: the client's default
    int retrieval_k = 5;
    SeverityPolicy severity;
    FusionConfig fusion;
    InstanceConfig instances;               // how unsafe frames are gathered into hazards
    core::ReportFormat report_format = core::ReportFormat::Formal;
    bool frame_selection = true;            // skip near-duplicate frames
    int max_frames_in_flight = 2;           // frames between B1 and B3 at once

    nlohmann::json toJson() const;
    // Fields missing from `j` keep their defaults.
    static StageSettings fromJson(const nlohmann::json& j);
};

}  // namespace sitewalk::ai::stages
