#pragma once
// The closed vocabularies of the inspection records (labels, statuses, kinds ...). Code
// compares the enums; the words below are their only spellings, used where a record
// leaves the program or comes back: SQL columns, the JSON export, command-line options.
// Words read back that are not listed here are refused by whoever reads them (the store
// as corrupt, the importer as a file it cannot read).
#include <array>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace sitewalk::core {

// Whether a frame shows a hazard.
enum class SafetyLabel { Safe, Unsafe };
// Where an inspection's frames came from.
enum class SourceKind { Simulator, Go2, Video, Camera, Import };
// How the clauses for a frame were found: words only, or words and embeddings.
enum class RetrievalMode { Bm25, Hybrid };
// An assessment's outcome: a verdict, no verdict, or a verdict held for the inspector.
enum class AssessmentStatus { Ok, Failed, Held };
// Where a finding stands in review.
enum class FindingStatus { Open, Confirmed, FalseAlarm, Resolved };
// Who wrote a finding: the report model or the inspector.
enum class FindingOrigin { Model, Human };
// The hazard categories the assessment and report stages name.
enum class HazardCategory { Falls, Housekeeping, Ppe, Electrical, StruckBy, Other };
// How a report is written out.
enum class ReportFormat { Formal, Checklist, Log };
// What an audit-log entry is about.
enum class AuditEntity { Finding, Frame, Report };
// What a map file of an inspection holds.
enum class MapFileKind { PointsPcd, OctomapBt, PoseGraphJson, GridPgm };
// The stage a model call served: B1 caption, B2 rules, B3 assessment, B4 report, or embedding.
enum class ModelStage { Caption, Rules, Assessment, Report, Embed };
// How a hazard's place on the map was found: its ray met the LiDAR map, or the floor, or
// neither (then only the direction from the camera is known).
enum class PlacementKind { Map, Floor, Bearing };
// What a webhook event announces.
enum class WebhookEvent { ReportReady, FindingStatusChanged };
// Where a webhook event stands: held (recorded while no webhook was set), waiting to be sent,
// received by the webhook, or refused for good.
enum class DeliveryState { Held, Pending, Delivered, Failed };

// One table of words per enum: `what` names the vocabulary in messages, `words` lists
// every value with its spelling.
template <class E>
struct Vocabulary;

template <>
struct Vocabulary<SafetyLabel> {
    static constexpr const char* what = "safety label";
    static constexpr std::pair<SafetyLabel, const char*> words[]{
        {SafetyLabel::Safe, "safe"}, {SafetyLabel::Unsafe, "unsafe"}};
};
template <>
struct Vocabulary<SourceKind> {
    static constexpr const char* what = "source kind";
    static constexpr std::pair<SourceKind, const char*> words[]{
        {SourceKind::Simulator, "simulator"}, {SourceKind::Go2, "go2"}, {SourceKind::Video, "video"},
        {SourceKind::Camera, "camera"}, {SourceKind::Import, "import"}};
};
template <>
struct Vocabulary<RetrievalMode> {
    static constexpr const char* what = "retrieval mode";
    static constexpr std::pair<RetrievalMode, const char*> words[]{
        {RetrievalMode::Bm25, "bm25"}, {RetrievalMode::Hybrid, "hybrid"}};
};
template <>
struct Vocabulary<AssessmentStatus> {
    static constexpr const char* what = "assessment status";
    static constexpr std::pair<AssessmentStatus, const char*> words[]{
        {AssessmentStatus::Ok, "ok"}, {AssessmentStatus::Failed, "failed"}, {AssessmentStatus::Held, "held"}};
};
template <>
struct Vocabulary<FindingStatus> {
    static constexpr const char* what = "finding status";
    static constexpr std::pair<FindingStatus, const char*> words[]{
        {FindingStatus::Open, "open"}, {FindingStatus::Confirmed, "confirmed"},
        {FindingStatus::FalseAlarm, "false_alarm"}, {FindingStatus::Resolved, "resolved"}};
};
template <>
struct Vocabulary<FindingOrigin> {
    static constexpr const char* what = "finding origin";
    static constexpr std::pair<FindingOrigin, const char*> words[]{
        {FindingOrigin::Model, "model"}, {FindingOrigin::Human, "human"}};
};
template <>
struct Vocabulary<HazardCategory> {
    static constexpr const char* what = "hazard category";
    static constexpr std::pair<HazardCategory, const char*> words[]{
        {HazardCategory::Falls, "falls"}, {HazardCategory::Housekeeping, "housekeeping"},
        {HazardCategory::Ppe, "ppe"}, {HazardCategory::Electrical, "electrical"},
        {HazardCategory::StruckBy, "struck_by"}, {HazardCategory::Other, "other"}};
};
template <>
struct Vocabulary<ReportFormat> {
    static constexpr const char* what = "report format";
    static constexpr std::pair<ReportFormat, const char*> words[]{
        {ReportFormat::Formal, "formal"}, {ReportFormat::Checklist, "checklist"}, {ReportFormat::Log, "log"}};
};
template <>
struct Vocabulary<AuditEntity> {
    static constexpr const char* what = "audit subject";
    static constexpr std::pair<AuditEntity, const char*> words[]{
        {AuditEntity::Finding, "finding"}, {AuditEntity::Frame, "frame"}, {AuditEntity::Report, "report"}};
};
template <>
struct Vocabulary<MapFileKind> {
    static constexpr const char* what = "map file kind";
    static constexpr std::pair<MapFileKind, const char*> words[]{
        {MapFileKind::PointsPcd, "points_pcd"}, {MapFileKind::OctomapBt, "octomap_bt"},
        {MapFileKind::PoseGraphJson, "pose_graph_json"}, {MapFileKind::GridPgm, "grid_pgm"}};
};
template <>
struct Vocabulary<ModelStage> {
    static constexpr const char* what = "model stage";
    static constexpr std::pair<ModelStage, const char*> words[]{
        {ModelStage::Caption, "B1"}, {ModelStage::Rules, "B2"}, {ModelStage::Assessment, "B3"},
        {ModelStage::Report, "B4"}, {ModelStage::Embed, "embed"}};
};

template <>
struct Vocabulary<PlacementKind> {
    static constexpr const char* what = "placement";
    static constexpr std::pair<PlacementKind, const char*> words[]{
        {PlacementKind::Map, "map"}, {PlacementKind::Floor, "floor"}, {PlacementKind::Bearing, "bearing"}};
};

template <>
struct Vocabulary<WebhookEvent> {
    static constexpr const char* what = "webhook event";
    static constexpr std::pair<WebhookEvent, const char*> words[]{
        {WebhookEvent::ReportReady, "report.ready"}, {WebhookEvent::FindingStatusChanged, "finding.status_changed"}};
};
template <>
struct Vocabulary<DeliveryState> {
    static constexpr const char* what = "delivery state";
    static constexpr std::pair<DeliveryState, const char*> words[]{
        {DeliveryState::Held, "held"}, {DeliveryState::Pending, "pending"}, {DeliveryState::Delivered, "delivered"},
        {DeliveryState::Failed, "failed"}};
};

template <class E>
concept VocabularyEnum = requires { Vocabulary<E>::words; };

template <VocabularyEnum E>
constexpr const char* toString(E value) {
    for (const auto& [v, word] : Vocabulary<E>::words)
        if (v == value) return word;
    return "?";
}

// "" for none: how an optional word is spelled in SQL and in the export.
template <VocabularyEnum E>
constexpr const char* toString(const std::optional<E>& value) {
    return value ? toString(*value) : "";
}

// The value `text` spells, or nullopt when it is not one of the words (exact, case included).
template <VocabularyEnum E>
constexpr std::optional<E> fromString(std::string_view text) {
    for (const auto& [v, word] : Vocabulary<E>::words)
        if (text == word) return v;
    return std::nullopt;
}

// Every value, in declaration order (for lists in the interface).
template <VocabularyEnum E>
constexpr std::array<E, std::size(Vocabulary<E>::words)> allValues() {
    std::array<E, std::size(Vocabulary<E>::words)> out{};
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = Vocabulary<E>::words[i].first;
    return out;
}

// "\"safe\" or \"unsafe\"", "\"open\", \"confirmed\", \"false_alarm\" or \"resolved\"": for messages.
template <VocabularyEnum E>
std::string spellings() {
    std::string out;
    const auto& words = Vocabulary<E>::words;
    const std::size_t n = std::size(words);
    for (std::size_t i = 0; i < n; ++i) {
        if (i > 0) out += i + 1 == n ? " or " : ", ";
        out += std::string("\"") + words[i].second + "\"";
    }
    return out;
}

}  // namespace sitewalk::core
