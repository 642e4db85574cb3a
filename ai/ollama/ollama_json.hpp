#pragma once
// Ollama's wire format: request bodies out, reply objects in. Pure functions, no I/O.
#include <string>
#include <string_view>

#include "ai/ollama/ollama_types.hpp"

namespace sitewalk::ai::ollama {

// The JSON body of POST /api/chat (images as raw base64, no data: prefix).
std::string chatBody(const ChatRequest& request, const std::string& default_keep_alive);

// Folds one reply object (a stream line or the whole non-stream reply) into `result`.
// Returns false when the object carries "error" (result.status is set then).
bool foldChatChunk(const nlohmann::json& chunk, ChatResult& result);

// Does a model name from /api/tags satisfy a configured name? "llama3.3" matches
// "llama3.3:latest"; "gemma3:12b" needs that tag.
bool modelNameMatches(std::string_view configured, std::string_view installed);

TagsResult parseTags(const nlohmann::json& body);
ShowResult parseShow(const nlohmann::json& body);
EmbedResult parseEmbed(const nlohmann::json& body);

// ModelCheck for `wanted` against the installed models.
ModelCheck checkInstalled(const std::vector<std::string>& wanted, const TagsResult& tags);

}  // namespace sitewalk::ai::ollama
