#pragma once
// Command-line options shared by `analyze` and `mission`: endpoint, models, report format,
// thresholds. Adds them to a parser and turns the parsed values into SessionOptions.
#include <QCommandLineParser>
#include <QString>
#include <optional>

#include "ai/stages/analysis_session.hpp"

namespace sitewalk::cli {

void addAnalysisOptions(QCommandLineParser& p);
// Returns an error message on a bad value.
std::optional<QString> readAnalysisOptions(const QCommandLineParser& p, ai::stages::SessionOptions& out);
// Records in `store` each frame the session's frame selection skips (near-duplicates), so the
// console shows them "skipped", not "pending", when the inspection is opened. Call it before
// the session runs; the store and the session live on the same thread.
void recordSkippedFrames(ai::stages::AnalysisSession& session, core::InspectionStore& store);

}  // namespace sitewalk::cli
