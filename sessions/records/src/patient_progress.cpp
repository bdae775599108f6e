#include "talus/sessions/patient_progress.hpp"

#include <nlohmann/json.hpp>

namespace talus::sessions {
namespace {

template <typename T>
nlohmann::json or_null(const std::optional<T>& value) {
    return value ? nlohmann::json(*value) : nlohmann::json();
}

nlohmann::json range_json(const kinematics::RangeOfMotion& range) {
    return {{"abduction_deg", {range.abduction.min_deg, range.abduction.max_deg}},
            {"dorsiflexion_deg", {range.dorsiflexion.min_deg, range.dorsiflexion.max_deg}},
            {"eversion_deg", {range.eversion.min_deg, range.eversion.max_deg}}};
}

nlohmann::json optional_json(const std::optional<int>& value) {
    return value ? nlohmann::json(*value) : nlohmann::json();
}

nlohmann::json pose_json(const kinematics::Angles& clinical_deg) {
    return {{"abduction_deg", clinical_deg.x()},
            {"dorsiflexion_deg", clinical_deg.y()},
            {"eversion_deg", clinical_deg.z()}};
}

nlohmann::json pain_event_json(const PainEvent& event) {
    return {{"t_s", event.t_s},
            {"commanded", pose_json(event.commanded_deg)},
            {"measured", event.measured_deg ? pose_json(*event.measured_deg) : nlohmann::json()},
            {"rating", optional_json(event.rating)}};
}

nlohmann::json cait_json(const CaitRecord& record) {
    const auto scores = cait_item_scores(record.answers);
    return {{"id", record.id},
            {"date", record.assessed_at},
            {"side", std::string(side_name(record.side))},
            {"score", record.score},
            {"answers", scores},
            {"answer_positions", record.answers.option_index},
            {"notes", record.notes}};
}

}  // namespace

PatientProgress patient_progress(const SessionStore& store, std::int64_t patient_id) {
    const auto patient = store.patient(patient_id);
    if (!patient) {
        throw StoreError(store.file().string() + ": no patient with id " + std::to_string(patient_id));
    }
    PatientProgress progress;
    progress.patient = *patient;
    progress.assessments = store.assessments(patient_id);
    progress.runs = store.achieved_ranges(patient_id);
    for (const AchievedRange& run : progress.runs) {
        progress.pain.push_back({run.run_id, store.pain_ratings(run.run_id), store.pain_events(run.run_id)});
    }
    progress.pain_stop_rule = store.pain_stop_rule(patient_id);
    progress.cait = store.cait_records(patient_id);
    return progress;
}

std::string patient_progress_to_json(const PatientProgress& progress) {
    nlohmann::json out;
    out["patient"] = {{"id", progress.patient.id}, {"code", progress.patient.code}};
    out["assessments"] = nlohmann::json::array();
    for (const RomAssessment& assessment : progress.assessments) {
        out["assessments"].push_back(
            {{"id", assessment.id},
             {"assessed_at", assessment.assessed_at},
             {"pain_free", range_json(assessment.pain_free)},
             {"notes", assessment.notes},
             {"assessed_by", or_null(assessment.assessed_by)},
             {"source", std::string(assessment_source_name(assessment.origin.source))},
             {"jog_speed_deg_s", or_null(assessment.origin.jog_speed_deg_s)},
             {"jog_run_id", or_null(assessment.origin.jog_run_id)}});
    }
    out["runs"] = nlohmann::json::array();
    for (std::size_t i = 0; i < progress.runs.size(); ++i) {
        const AchievedRange& run = progress.runs[i];
        nlohmann::json item{{"run_id", run.run_id},
                            {"started_at", run.started_at},
                            {"sample_count", run.sample_count},
                            {"measured", run.measured},
                            {"user", or_null(run.user_name)}};
        item["outcome"] =
            run.outcome ? nlohmann::json(std::string(outcome_name(*run.outcome))) : nlohmann::json();
        if (run.sample_count > 0) {
            item["achieved"] = range_json(run.range);
        }
        const RunPain pain =
            i < progress.pain.size() ? progress.pain[i] : RunPain{run.run_id, PainRatings{}, {}};
        item["pain_before"] = optional_json(pain.ratings.before);
        item["pain_after"] = optional_json(pain.ratings.after);
        item["pain_events"] = nlohmann::json::array();
        for (const PainEvent& event : pain.events) {
            item["pain_events"].push_back(pain_event_json(event));
        }
        out["runs"].push_back(item);
    }
    out["pain_stop_rule"] = optional_json(progress.pain_stop_rule);
    out["cait"] = nlohmann::json::array();
    for (const CaitRecord& record : progress.cait) {
        out["cait"].push_back(cait_json(record));
    }
    return out.dump(2) + "\n";
}

}  // namespace talus::sessions
