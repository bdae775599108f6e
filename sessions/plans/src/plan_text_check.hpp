#pragma once
// Internal: the text of a plan (its name, patient code, source and notes) as check_plan accepts it: UTF-8,
// bounded in length (plan_limits.hpp), and free of what would change how a screen, a report or a terminal
// shows it: control characters (C0, DEL, C1, escape sequences among them) and bidirectional embeddings,
// overrides and isolates; notes and the source may hold tabs and line breaks.
#include "talus/sessions/session_plan.hpp"

namespace talus::sessions::detail {

/// Throws PlanError naming the first text field that breaks a rule, and the rule.
void check_plan_text(const SessionPlan& plan);

}  // namespace talus::sessions::detail
