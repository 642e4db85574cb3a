#include "app/cli/cli_text.hpp"

#include <nlohmann/json.hpp>

#include "app/common/program_language.hpp"

namespace sitewalk::cli {

QString installTranslator(QCoreApplication& app) {
    return app::installProgramTranslator(app, QStringLiteral("sitewalk_cli"), "sitewalk-cli");
}

std::string jsonOutput(const nlohmann::json& j) {
    return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace sitewalk::cli
