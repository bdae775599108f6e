#pragma once
// The limits a plan is checked against, sample by sample (plan_validation.hpp).
#include <optional>
#include <string_view>

namespace talus::sessions {

enum class Limit {
    kNotFinite,
    kStrokeMin,
    kStrokeMax,
    kUniversalJoint,
    kSphericalJoint,
    kActuatorSpeed,
    kActuatorForce,  // the worst leg force of a session at the pose above the rating (session_leg_force)
    kAnkleShift,     // the ankle's axis moved farther from its neutral place than the profile allows
    kConditionNumber,
    kClinicalRange,
    kPatientRange,
};
/// "not_finite", "stroke_min", "stroke_max", "universal_joint", "spherical_joint", "actuator_speed",
/// "actuator_force", "ankle_shift", "condition_number", "clinical_range", "patient_range" (stable names
/// used in JSON).
std::string_view limit_name(Limit limit);
std::optional<Limit> limit_from_name(std::string_view name);

/// The clinical range and the patient's pain-free range: limits on one axis, not on one leg.
constexpr bool is_range_limit(Limit limit) {
    return limit == Limit::kClinicalRange || limit == Limit::kPatientRange;
}

}  // namespace talus::sessions
