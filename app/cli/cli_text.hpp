#pragma once
// The CLI's words: every message a user reads goes through tr() here, in one translation
// context, so lupdate finds them all (translations/sitewalk_cli_*.ts) and the language the
// user asked for applies everywhere.
#include <QCoreApplication>
#include <QString>

namespace sitewalk::cli {

// lupdate files every tr("...") call inside namespace sitewalk::cli under this context.
inline QString tr(const char* text) { return QCoreApplication::translate("sitewalk::cli", text); }

// Picks the language: SITEWALK_LANG ("en", "es") if set, else the system locale's
// (LANGUAGE / LC_ALL / LC_MESSAGES / LANG), else English. Returns the code in use; a code we
// have no translation for falls back to English with a note on stderr.
QString installTranslator(QCoreApplication& app);

}  // namespace sitewalk::cli
