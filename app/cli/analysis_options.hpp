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

}  // namespace sitewalk::cli
