#include "runtime/inspection_setup.hpp"

#include <QDateTime>
#include <QRegularExpression>
#include <QString>

#include "core/review/record_json.hpp"

namespace sitewalk::runtime {

namespace {
std::string usualRobot(SourceKind kind) {
    switch (kind) {
        case SourceKind::Simulator: return "Unitree Go2 EDU (simulated)";
        case SourceKind::Go2: return "Unitree Go2 EDU";
        case SourceKind::Camera: return "none (on foot)";
        case SourceKind::Video:
        case SourceKind::Import: return {};
    }
    return {};
}
}  // namespace

std::unique_ptr<core::InspectionStore> createInspection(const std::filesystem::path& dir, const InspectionSetup& setup) {
    core::InspectionInfo info;
    info.site = setup.site;
    info.source_kind = setup.kind;
    info.source = setup.source;
    info.robot = setup.robot.empty() ? usualRobot(setup.kind) : setup.robot;
    info.inspector = setup.inspector;
    info.started_at = core::wallNow();
    nlohmann::json settings = setup.settings.is_object() ? setup.settings : nlohmann::json::object();
    if (setup.camera) settings["camera"] = nlohmann::json::parse(core::review::toJson(*setup.camera).dump());
    info.settings_json = settings.dump();
    return core::InspectionStore::create(dir, info);
}

std::filesystem::path newInspectionFolder(const std::filesystem::path& parent, const std::string& label) {
    QString clean = QString::fromStdString(label);
    clean.replace(QRegularExpression("[^A-Za-z0-9_-]+"), "-");
    const std::string stem = (QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss") + "-" + clean).toStdString();
    std::filesystem::path dir = parent / stem;
    for (int n = 2; std::filesystem::exists(dir); ++n) dir = parent / (stem + "-" + std::to_string(n));
    return dir;
}

std::string frameSource(SourceKind kind, const std::string& source) {
    switch (kind) {
        case SourceKind::Simulator: return "sim:" + source;
        case SourceKind::Go2: return source.empty() ? "go2" : "go2:" + source;
        case SourceKind::Camera: return "camera:" + source;
        case SourceKind::Video: return "video:" + source;
        case SourceKind::Import: return "import";
    }
    return {};
}

}  // namespace sitewalk::runtime
