#include "talus/sessions/validation_report_json.hpp"

#include <array>

#include <nlohmann/json.hpp>

#include "talus/kinematics/pose.hpp"

namespace talus::sessions {
namespace {

using kinematics::kAxisNames;

nlohmann::json violation_json(const Violation& violation) {
    nlohmann::json item;
    item["limit"] = std::string(limit_name(violation.limit));
    item["exercise"] = violation.exercise_index;
    item["repetition"] = violation.repetition;
    item["phase"] = std::string(phase_name(violation.phase));
    if (violation.leg >= 0) {
        item["leg"] = violation.leg;  // 0-based, as every index in this output
    }
    if (violation.axis >= 0 && violation.axis < 3) {
        item["axis"] = kAxisNames[violation.axis];
    }
    item["start_s"] = violation.start_s;
    item["end_s"] = violation.end_s;
    item["value"] = violation.value;
    item["bound"] = violation.bound;
    item["unit"] = violation.unit;
    if (violation.limit == Limit::kActuatorSpeed) {
        item["between_samples"] = violation.between_samples;
    }
    if (violation.suggestion) {
        item["suggestion"] = {{"field", field_path(violation.suggestion->field)},
                              {"current", violation.suggestion->current},
                              {"suggested", violation.suggestion->suggested},
                              {"text", violation.suggestion->text}};
    }
    item["message"] = violation.message;
    return item;
}

}  // namespace

std::string validation_report_to_json(const ValidationReport& report) {
    nlohmann::json out;
    out["valid"] = report.valid();
    out["samples_checked"] = report.samples_checked;
    out["side"] = std::string(kinematics::kFootSideNames.name(report.side));
    out["duration_s"] = report.duration_s;
    out["violations"] = nlohmann::json::array();
    for (const Violation& violation : report.violations) {
        out["violations"].push_back(violation_json(violation));
    }
    return out.dump(2) + "\n";
}

}  // namespace talus::sessions
