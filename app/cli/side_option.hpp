#pragma once
// --side left|right: the foot on the platform, which a plan is mirrored onto the platform by
// (kinematics/foot_side.hpp). The same plan can be valid for one foot and not the other.
#include <optional>
#include <string>

#include "argument_list.hpp"
#include "talus/kinematics/foot_side.hpp"
#include "talus/sessions/patient.hpp"
#include "talus/sessions/session_plan.hpp"

namespace talus::cli {

struct ChosenSide {
    kinematics::FootSide side = kinematics::FootSide::kRight;
    /// "option" (--side), "patient" (the patient's recorded injured side) or "default" (neither: the right
    /// foot, which the platform's drawings show).
    std::string source;
};

/// --side when given (UsageError for anything but left or right), nothing when not.
std::optional<kinematics::FootSide> side_option(const ArgumentList& arguments);

/// --side when given; else the patient's injured side when recorded; else the right foot.
ChosenSide side_from_option(const ArgumentList& arguments, const std::optional<sessions::Patient>& patient);

/// The plan's patient, for its side: looked up by the plan's patient code in --db, or in the default
/// database when that file exists (an analysis command never creates a database). Nothing when the plan
/// names no patient, there is no database or the code is not in it.
std::optional<sessions::Patient> plan_patient(const ArgumentList& arguments,
                                              const sessions::SessionPlan& plan);

}  // namespace talus::cli
