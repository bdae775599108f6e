#include "talus/sessions/limit.hpp"

#include "talus/kinematics/enum_names.hpp"

namespace talus::sessions {
namespace {

constexpr EnumNames<Limit, 11> kLimitNames{{{
    {Limit::kNotFinite, "not_finite"},
    {Limit::kStrokeMin, "stroke_min"},
    {Limit::kStrokeMax, "stroke_max"},
    {Limit::kUniversalJoint, "universal_joint"},
    {Limit::kSphericalJoint, "spherical_joint"},
    {Limit::kActuatorSpeed, "actuator_speed"},
    {Limit::kActuatorForce, "actuator_force"},
    {Limit::kAnkleShift, "ankle_shift"},
    {Limit::kConditionNumber, "condition_number"},
    {Limit::kClinicalRange, "clinical_range"},
    {Limit::kPatientRange, "patient_range"},
}}};

}  // namespace

std::string_view limit_name(Limit limit) {
    return kLimitNames.name(limit);
}

std::optional<Limit> limit_from_name(std::string_view name) {
    return kLimitNames.from_name(name);
}

}  // namespace talus::sessions
