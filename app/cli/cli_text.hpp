#pragma once
// The CLI's words: every message a user reads goes through tr() here, in one translation
// context, so lupdate finds them all (translations/sitewalk_cli_*.ts) and the language the
// user asked for applies everywhere.
#include <QCoreApplication>
#include <QString>
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace sitewalk::cli {

// lupdate files every tr("...") call inside namespace sitewalk::cli under this context.
inline QString tr(const char* text) { return QCoreApplication::translate("sitewalk::cli", text); }

// Picks the language: SITEWALK_LANG ("en", "es") if set, else the system locale's
// (LANGUAGE / LC_ALL / LC_MESSAGES / LANG), else English. Returns the code in use; a code we
// have no translation for falls back to English with a note on stderr.
QString installTranslator(QCoreApplication& app);

// `j` as the indented text a --json option prints. Text that is not valid UTF-8 (a name in
// someone else's inspection, a file name) is printed with U+FFFD for the bad bytes, where
// dump() would throw.
std::string jsonOutput(const nlohmann::json& j);

}  // namespace sitewalk::cli
