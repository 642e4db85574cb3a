#pragma once
// The Ollama requests of the four stages, built from templates and stored artifacts.
// Pure functions: the same inputs give byte-identical requests (the cache relies on it).
#include <string>
#include <vector>

#include "ai/ollama/ollama_types.hpp"
#include "ai/stages/hazard_instances.hpp"
#include "ai/stages/prompt_template.hpp"
#include "ai/stages/reply_parsing.hpp"
#include "ai/stages/stage_settings.hpp"
#include "ai/stages/temporal_fusion.hpp"
#include "core/store/records.hpp"

namespace sitewalk::ai::stages {

struct RetrievedText {
    std::string clause_id;
    std::string section;
    std::string title;
    std::string text;
    double score = 0;
};

ollama::ChatRequest captionRequest(const PromptTemplate& tpl, const core::FrameRecord& frame,
                                   std::vector<std::uint8_t> image, const StageSettings& s);
ollama::ChatRequest rulesRequest(const PromptTemplate& tpl, const std::string& caption,
                                 const std::vector<RetrievedText>& clauses, const StageSettings& s);
ollama::ChatRequest assessRequest(const PromptTemplate& tpl, const core::FrameRecord& frame,
                                  std::vector<std::uint8_t> image, const std::vector<core::RuleRecord>& rules,
                                  const StageSettings& s);

// One row per assessed frame, in time order, for B4.
// The model is told frames by their index (the number the trace labels and the reports
// show), never by their row id, so what it writes about a frame names the frame people see.
struct ReportRow {
    core::Id frame_id = 0;
    int frame_index = 0;
    double t_s = 0;
    core::AssessmentStatus status = core::AssessmentStatus::Ok;
    std::optional<core::SafetyLabel> label;
    core::HazardCategory category = core::HazardCategory::Other;
    std::string reason;
    int severity = 0;
    std::vector<std::string> clause_ids;
};
ollama::ChatRequest reportRequest(const PromptTemplate& tpl, const core::InspectionInfo& info,
                                  const std::vector<ReportRow>& rows, const std::vector<HazardInstance>& hazards,
                                  const StageSettings& s);

// The original conversation, the bad reply, and the repair template's request.
ollama::ChatRequest repairRequest(const ollama::ChatRequest& original, const std::string& bad_reply,
                                  const std::string& problem, const PromptTemplate& repair);

// sha256 (hex) of the request body as sent; the cache key of a model call.
std::string promptHash(const ollama::ChatRequest& request);
std::string requestBody(const ollama::ChatRequest& request);

// The options as recorded in ModelCallRecord.options_json.
std::string optionsJson(const ollama::ChatRequest& request);

}  // namespace sitewalk::ai::stages
