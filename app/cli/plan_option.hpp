#pragma once
#include "argument_list.hpp"
#include "talus/sessions/session_plan.hpp"

namespace talus::cli {

/// The plan file named by the one positional argument; throws UsageError when there is none (or more),
/// and a PlanError whose message names the file and the field when it is malformed.
sessions::SessionPlan plan_from_positional(const ArgumentList& arguments);

}  // namespace talus::cli
