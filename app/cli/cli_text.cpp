#include "app/cli/cli_text.hpp"

#include "app/common/program_language.hpp"

namespace sitewalk::cli {

QString installTranslator(QCoreApplication& app) {
    return app::installProgramTranslator(app, QStringLiteral("sitewalk_cli"), "sitewalk-cli");
}

}  // namespace sitewalk::cli
