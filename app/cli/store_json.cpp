#include "store_json.hpp"

namespace talus::cli {
namespace {

template <typename T>
nlohmann::json or_null(const std::optional<T>& value) {
    return value ? nlohmann::json(*value) : nlohmann::json();
}

nlohmann::json range_json(const kinematics::AngleRange& range) {
    return {range.min_deg, range.max_deg};
}

}  // namespace

nlohmann::json to_json(const sessions::Patient& patient) {
    return {{"id", patient.id},
            {"code", patient.code},
            {"name", patient.name},
            {"birth_year", or_null(patient.birth_year)},
            {"sport", patient.sport},
            {"injured_side", patient.injured_side
                                 ? nlohmann::json(std::string(sessions::side_name(*patient.injured_side)))
                                 : nlohmann::json()},
            {"notes", patient.notes},
            {"ankle_axis_height_m", or_null(patient.ankle_axis_height_m)},
            {"created_at", patient.created_at}};
}

nlohmann::json to_json(const sessions::RomAssessment& assessment) {
    return {{"id", assessment.id},
            {"patient_id", assessment.patient_id},
            {"assessed_at", assessment.assessed_at},
            {"abduction_deg", range_json(assessment.pain_free.abduction)},
            {"dorsiflexion_deg", range_json(assessment.pain_free.dorsiflexion)},
            {"eversion_deg", range_json(assessment.pain_free.eversion)},
            {"notes", assessment.notes},
            {"assessed_by", or_null(assessment.assessed_by)},
            {"source", std::string(sessions::assessment_source_name(assessment.origin.source))},
            {"jog_speed_deg_s", or_null(assessment.origin.jog_speed_deg_s)},
            {"jog_run_id", or_null(assessment.origin.jog_run_id)}};
}

nlohmann::json to_json(const sessions::RunRecord& run) {
    return {{"id", run.id},
            {"patient_id", run.patient_id},
            {"patient", run.patient_code},
            {"plan_id", or_null(run.plan_id)},
            {"plan", run.plan_name},
            {"device", run.device},
            {"started_at", run.started_at},
            {"ended_at", or_null(run.ended_at)},
            {"outcome", run.outcome ? std::string(outcome_name(*run.outcome)) : std::string("interrupted")},
            {"samples", run.sample_count},
            {"user", or_null(run.user_name)},
            {"kind", std::string(sessions::run_kind_name(run.kind))}};
}

nlohmann::json to_json(const sessions::StoredEvent& event) {
    return {{"id", event.id},
            {"t_s", event.event.t_s},
            {"kind", std::string(event_kind_name(event.event.kind))},
            {"message", event.event.message},
            {"code", event.event.code.empty() ? nlohmann::json(nullptr) : nlohmann::json(event.event.code)},
            {"args", event.event.args}};
}

}  // namespace talus::cli
