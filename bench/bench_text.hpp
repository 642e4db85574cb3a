#pragma once
// The benchmarks' words: every message a user reads goes through tr() here, in one
// translation context, so lupdate finds them all (translations/sitewalk_bench_*.ts).
#include <QCoreApplication>
#include <QString>

namespace sitewalk::bench {

// lupdate files every tr("...") call inside namespace sitewalk::bench under this context.
inline QString tr(const char* text) { return QCoreApplication::translate("sitewalk::bench", text); }

}  // namespace sitewalk::bench
