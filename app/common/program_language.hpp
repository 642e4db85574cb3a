#pragma once
// The language of a command-line program (sitewalk-cli, sitewalk-bench): each has its own
// messages compiled into its resources as :/i18n/<catalogue>_<code>.qm.
#include <QCoreApplication>
#include <QString>

namespace sitewalk::app {

// Picks the language: SITEWALK_LANG ("en", "es") if set, else the system locale's
// (LANGUAGE / LC_ALL / LC_MESSAGES / LANG), else English. Installs the program's messages
// and Qt's own words in it. Returns the code in use; a code we have no translation for falls
// back to English, with a note on stderr (naming `program`) when SITEWALK_LANG asked for it.
QString installProgramTranslator(QCoreApplication& app, const QString& catalogue, const char* program);

// The language the user's system asks for, by the same rule (SITEWALK_LANG, then LANGUAGE,
// LC_ALL / LC_MESSAGES / LANG): a lower-case code ("es", "fr"), "en" for C / POSIX or nothing.
// The console uses it until the inspector picks a language in Settings.
QString systemLanguageCode();

}  // namespace sitewalk::app
