#include "plan_option.hpp"

#include <stdexcept>

#include "talus/sessions/plan_json.hpp"

namespace talus::cli {

sessions::SessionPlan plan_from_positional(const ArgumentList& arguments) {
    const auto& positionals = arguments.positionals();
    if (positionals.empty()) {
        throw UsageError("which plan? give the plan file");
    }
    if (positionals.size() > 1) {
        throw UsageError("one plan file at a time, got '" + positionals[1] + "' too");
    }
    const std::string& file = positionals.front();
    try {
        return sessions::load_plan(file);
    } catch (const sessions::PlanError& error) {
        const std::string what = error.what();
        // "plan.json: exercises[2].speed_deg_s: must be ..." (load_plan names the file when it cannot read
        // it).
        throw std::runtime_error(what.rfind(file, 0) == 0 ? what : file + ": " + what);
    }
}

}  // namespace talus::cli
