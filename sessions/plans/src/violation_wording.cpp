#include "talus/sessions/violation_wording.hpp"

#include <array>
#include <sstream>

#include "talus/kinematics/pose.hpp"

namespace talus::sessions {
namespace {

using kinematics::kAxisNames;

std::string number(double value, int precision = 4) {
    std::ostringstream text;
    text.precision(precision);
    text << value;
    return text.str();
}

std::string from_to(const Suggestion& suggestion, const std::string& unit = "") {
    return " from " + number(suggestion.current) + unit + " to " + number(suggestion.suggested) + unit;
}

std::string range_suggestion(const Suggestion& suggestion, const Violation& violation) {
    const std::string which =
        violation.limit == Limit::kPatientRange ? "the patient's pain-free " : "the device's clinical ";
    return "set " + field_name(suggestion.field) + from_to(suggestion) + " (" + which +
           kAxisNames[violation.axis] + " limit " + number(violation.bound) + " deg)";
}

std::string speed_suggestion(const Suggestion& suggestion, const Violation& violation) {
    const std::string reason = " (leg " + std::to_string(violation.leg + 1) + " reached " +
                               number(violation.value) + " m/s, the actuators' limit is " +
                               number(violation.bound) + " m/s)";
    if (suggestion.field.setting == PlanSetting::kKeyframeTime) {
        return "stretch the keyframe times by " + number(suggestion.scale, 3) + " (the last one" +
               from_to(suggestion, " s") + ")" + reason;
    }
    return "lower " + field_name(suggestion.field) + from_to(suggestion) + reason;
}

std::string pose_suggestion(const Suggestion& suggestion, const Violation& violation,
                            const SessionPlan& plan) {
    const std::string reason = " (" + std::string(limit_name(violation.limit)) + ")";
    const Exercise& exercise = plan.exercises.at(static_cast<std::size_t>(suggestion.field.exercise));
    switch (suggestion.field.setting) {
        case PlanSetting::kDorsiflexionRange:
        case PlanSetting::kEversionRange: {
            const double scale = suggestion.scale;
            const DegreeRange& theta = exercise.dorsiflexion_range;
            const DegreeRange& phi = exercise.eversion_range;
            return "scale both ranges by " + number(scale, 2) + ": dorsiflexion_deg [" +
                   number(theta.from_deg * scale, 3) + ", " + number(theta.to_deg * scale, 3) +
                   "], eversion_deg [" + number(phi.from_deg * scale, 3) + ", " +
                   number(phi.to_deg * scale, 3) + "]" + reason;
        }
        case PlanSetting::kKeyframeAngle:
            return "move keyframe " + std::to_string(suggestion.field.index) +
                   " towards neutral by a factor " + number(suggestion.scale, 2) + " (" +
                   field_name(suggestion.field) + " " + number(suggestion.current) + " to " +
                   number(suggestion.suggested) + ")" + reason;
        default: {
            const int axis = movement_axis(exercise.movement);
            return "set " + field_name(suggestion.field) + from_to(suggestion) +
                   ", the farthest the device reaches along " + (axis >= 0 ? kAxisNames[axis] : "its axis") +
                   reason;
        }
    }
}

}  // namespace

std::string describe_suggestion(const Suggestion& suggestion, const Violation& violation,
                                const SessionPlan& plan) {
    if (is_range_limit(violation.limit)) {
        return range_suggestion(suggestion, violation);
    }
    if (violation.limit == Limit::kActuatorSpeed) {
        return speed_suggestion(suggestion, violation);
    }
    return pose_suggestion(suggestion, violation, plan);
}

std::string describe_violation(const Violation& violation, const SessionPlan& plan, double rate_hz) {
    std::ostringstream text;
    text << "exercise " << violation.exercise_index + 1;
    if (violation.exercise_index < static_cast<int>(plan.exercises.size())) {
        text << " (" << movement_name(plan.exercises[violation.exercise_index].movement) << ")";
    }
    if (violation.repetition >= 0) {
        text << ", repetition " << violation.repetition + 1;
    } else {
        text << ", " << phase_name(violation.phase);
    }
    text << ", " << number(violation.start_s, 6) << "-" << number(violation.end_s, 6) << " s: ";
    switch (violation.limit) {
        case Limit::kNotFinite:
            text << "the pose is not a finite number";
            break;
        case Limit::kStrokeMin:
        case Limit::kStrokeMax:
            text << "leg " << violation.leg + 1 << " length " << number(violation.value) << " m "
                 << (violation.limit == Limit::kStrokeMax ? "above the stroke maximum "
                                                          : "below the stroke minimum ")
                 << number(violation.bound) << " m";
            break;
        case Limit::kUniversalJoint:
        case Limit::kSphericalJoint:
            text << "leg " << violation.leg + 1 << " "
                 << (violation.limit == Limit::kUniversalJoint ? "universal" : "spherical") << " joint at "
                 << number(violation.value) << " deg, beyond its limit " << number(violation.bound) << " deg";
            break;
        case Limit::kActuatorSpeed:
            if (violation.between_samples) {
                text << "leg " << violation.leg + 1 << " jumps " << number(violation.value * 1000.0 / rate_hz)
                     << " mm from one sample to the next (" << number(violation.value)
                     << " m/s), above the actuator limit " << number(violation.bound) << " m/s";
            } else {
                text << "leg " << violation.leg + 1 << " moves at " << number(violation.value)
                     << " m/s, above the actuator limit " << number(violation.bound) << " m/s";
            }
            break;
        case Limit::kActuatorForce:
            text << "leg " << violation.leg + 1 << " would carry " << number(violation.value)
                 << " N under the session's loads, above the actuators' rating " << number(violation.bound)
                 << " N";
            break;
        case Limit::kAnkleShift:
            text << "the ankle's axis would move " << number(violation.value * 1000.0)
                 << " mm from where it is at neutral, above the profile's bound "
                 << number(violation.bound * 1000.0) << " mm (ankle_shift_max_m)";
            break;
        case Limit::kConditionNumber:
            text << "orientation Jacobian condition number "
                 << (violation.value >= 1e300 ? std::string("infinite (a singular pose)")
                                              : number(violation.value))
                 << " above the bound " << number(violation.bound) << " (too close to a singular pose)";
            break;
        case Limit::kClinicalRange:
        case Limit::kPatientRange:
            text << kAxisNames[violation.axis] << " " << number(violation.value) << " deg "
                 << (violation.value > violation.bound ? "above" : "below")
                 << (violation.limit == Limit::kPatientRange ? " the patient's pain-free " : " the clinical ")
                 << (violation.value > violation.bound ? "maximum " : "minimum ") << number(violation.bound)
                 << " deg";
            break;
    }
    if (violation.suggestion) {
        text << "; suggestion: " << describe_suggestion(*violation.suggestion, violation, plan);
    }
    return text.str();
}

}  // namespace talus::sessions
