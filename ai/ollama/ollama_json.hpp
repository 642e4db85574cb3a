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

// A model name as Ollama resolves it: lower case, ":latest" when it names no tag (a ':' before
// the last '/' is a registry's port, not a tag).
std::string canonicalModelName(std::string_view name);
// Does a model name from /api/tags satisfy a configured name? As Ollama resolves names:
// case-insensitive, and a name without a tag means ":latest" ("llama3.3" matches
// "Llama3.3:latest"; "gemma3:12b" needs that tag).
bool modelNameMatches(std::string_view configured, std::string_view installed);

// Whether an error text is Ollama's own word that a model is not installed
// ("model \"x\" not found, try pulling it first", "model 'x' not found"), not just any 404.
bool isModelNotFound(std::string_view error);

TagsResult parseTags(const nlohmann::json& body);
ShowResult parseShow(const nlohmann::json& body);
EmbedResult parseEmbed(const nlohmann::json& body);

// ModelCheck for `wanted` against the installed models.
ModelCheck checkInstalled(const std::vector<std::string>& wanted, const TagsResult& tags);
// Adds to `check` what `need` lacks of the capabilities `shown` lists (incapable + message).
void checkCapabilities(const ModelNeed& need, const ShowResult& shown, ModelCheck& check);

}  // namespace sitewalk::ai::ollama
