#pragma once
// A validation suggestion applied to a plan: the field it names (a JSON path such as
// "exercises[1].to_deg" or "exercises[0].dorsiflexion_deg[1]") set to the suggested value.
#include "talus/sessions/plan_validation.hpp"
#include "talus/sessions/session_plan.hpp"

namespace talus::ui {

/// Throws sessions::PlanError naming the path when the plan has no such field or the result is not a plan.
sessions::SessionPlan apply_suggestion(const sessions::SessionPlan& plan,
                                       const sessions::Suggestion& suggestion);

}  // namespace talus::ui
