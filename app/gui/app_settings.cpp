#include "app/gui/app_settings.hpp"

#include <cmath>

namespace sitewalk::gui {

namespace {
QString thresholdKey(core::HazardCategory c) { return QStringLiteral("threshold_") + QLatin1String(core::toString(c)); }
}  // namespace

AppSettings AppSettings::load(QSettings& s) {
    AppSettings a;
    s.beginGroup("settings");
    a.ollama_endpoint = s.value("ollama_endpoint", a.ollama_endpoint).toString();
    a.model_b1 = s.value("model_b1", a.model_b1).toString();
    a.model_b2 = s.value("model_b2", a.model_b2).toString();
    a.model_b3 = s.value("model_b3", a.model_b3).toString();
    a.model_b4 = s.value("model_b4", a.model_b4).toString();
    // The settings file can be edited by hand: a value the dialog could not have saved (nan,
    // inf, out of its range, not a number, a word this SiteWalk does not know) keeps the default.
    bool ok = false;
    const double rate = s.value("frame_rate", a.frame_rate).toDouble(&ok);
    if (ok && std::isfinite(rate) && rate >= kMinFrameRate && rate <= kMaxFrameRate) a.frame_rate = rate;
    for (int* wait : {&a.first_load_timeout_s, &a.first_token_timeout_s}) {
        const char* key = wait == &a.first_load_timeout_s ? "first_load_timeout_s" : "first_token_timeout_s";
        const int seconds = s.value(key, *wait).toInt(&ok);
        if (ok && seconds >= kMinTimeout && seconds <= kMaxTimeout) *wait = seconds;
    }
    for (const auto c : core::allValues<core::HazardCategory>()) {
        const int threshold = s.value(thresholdKey(c), a.severity_threshold[c]).toInt(&ok);
        if (ok && threshold >= 1 && threshold <= 5) a.severity_threshold[c] = threshold;
    }
    a.retrieval_mode = core::fromString<core::RetrievalMode>(
                           s.value("retrieval_mode", core::toString(a.retrieval_mode)).toString().toStdString())
                           .value_or(a.retrieval_mode);
    a.embedding_model = s.value("embedding_model", a.embedding_model).toString();
    a.language = s.value("language", a.language).toString();
    a.theme = s.value("theme", a.theme).toString();
    a.large_controls = s.value("large_controls", a.large_controls).toBool();
    a.scene = s.value("scene", a.scene).toString();
    a.go2_interface = s.value("go2_interface", a.go2_interface).toString();
    a.go2_domain = s.value("go2_domain", a.go2_domain).toInt();
    a.go2_lidar_topic = s.value("go2_lidar_topic", a.go2_lidar_topic).toString();
    s.endGroup();
    return a;
}

void AppSettings::save(QSettings& s) const {
    s.beginGroup("settings");
    s.setValue("ollama_endpoint", ollama_endpoint);
    s.setValue("model_b1", model_b1);
    s.setValue("model_b2", model_b2);
    s.setValue("model_b3", model_b3);
    s.setValue("model_b4", model_b4);
    s.setValue("frame_rate", frame_rate);
    s.setValue("first_load_timeout_s", first_load_timeout_s);
    s.setValue("first_token_timeout_s", first_token_timeout_s);
    for (const auto& [category, threshold] : severity_threshold) s.setValue(thresholdKey(category), threshold);
    s.setValue("retrieval_mode", QLatin1String(core::toString(retrieval_mode)));
    s.setValue("embedding_model", embedding_model);
    s.setValue("language", language);
    s.setValue("theme", theme);
    s.setValue("large_controls", large_controls);
    s.setValue("scene", scene);
    s.setValue("go2_interface", go2_interface);
    s.setValue("go2_domain", go2_domain);
    s.setValue("go2_lidar_topic", go2_lidar_topic);
    s.endGroup();
}

}  // namespace sitewalk::gui
