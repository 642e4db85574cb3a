#pragma once
// The console's settings, kept with QSettings. Plain struct; load/save on the GUI thread.
#include <QMap>
#include <QSettings>
#include <QString>
#include <QStringList>
#include <map>

#include "ai/stages/ollama_embedder.hpp"
#include "core/store/vocabulary.hpp"

namespace sitewalk::gui {

// The analysis frame rate the settings offer (frames per second).
constexpr double kMinFrameRate = 0.1;
constexpr double kMaxFrameRate = 10.0;
// The waits for a model's first token the settings offer (seconds): up to an hour, as the CLI.
constexpr int kMinTimeout = 1;
constexpr int kMaxTimeout = 3600;

struct AppSettings {
    QString ollama_endpoint = QStringLiteral("http://127.0.0.1:11434");
    // Model per stage (paper defaults).
    QString model_b1 = QStringLiteral("gemma3:12b");
    QString model_b2 = QStringLiteral("llama3.3");
    QString model_b3 = QStringLiteral("gemma3:12b");
    QString model_b4 = QStringLiteral("deepseek-r1");
    double frame_rate = 1.0;  // frames per second sent to analysis, kMinFrameRate..kMaxFrameRate
    // Seconds a model's first request may wait for its first token while the server loads it,
    // and any later request (the CLI's --first-load-timeout and --first-token-timeout).
    int first_load_timeout_s = 300;   // kMinTimeout..kMaxTimeout
    int first_token_timeout_s = 60;   // kMinTimeout..kMaxTimeout
    // Severity at or above which a frame of that category counts as unsafe (paper: 4).
    // Kept as "threshold_<category word>".
    std::map<core::HazardCategory, int> severity_threshold{
        {core::HazardCategory::Falls, 4},      {core::HazardCategory::Housekeeping, 4},
        {core::HazardCategory::Ppe, 4},        {core::HazardCategory::Electrical, 4},
        {core::HazardCategory::StruckBy, 4},   {core::HazardCategory::Other, 4}};
    core::RetrievalMode retrieval_mode = core::RetrievalMode::Hybrid;  // kept as its word
    // The model hybrid retrieval embeds the regulations and each frame's caption with.
    QString embedding_model = QString::fromLatin1(ai::stages::kDefaultEmbeddingModel);
    QString language;  // "en" | "es", or "" for the system's language (the default)
    QString theme = QStringLiteral("normal");            // "normal" | "daylight"
    bool large_controls = false;
    // Start dialog memory
    QString scene = QStringLiteral("A");
    QString go2_interface = QStringLiteral("eth0");
    int go2_domain = 0;
    QString go2_lidar_topic = QStringLiteral("rt/utlidar/cloud");

    static AppSettings load(QSettings& s);
    void save(QSettings& s) const;
    bool operator==(const AppSettings&) const = default;
};

}  // namespace sitewalk::gui
