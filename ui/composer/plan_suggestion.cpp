#include "composer/plan_suggestion.hpp"

#include <cmath>
#include <regex>

#include <nlohmann/json.hpp>

#include "talus/sessions/plan_json.hpp"

namespace talus::ui {

namespace {

// "exercises[1].to_deg" -> "/exercises/1/to_deg": the plan file's paths as JSON pointers.
nlohmann::json::json_pointer pointer_of(const std::string& path) {
    static const std::regex index_pattern(R"(\[(\d+)\])");
    std::string pointer = std::regex_replace(path, index_pattern, "/$1");
    for (char& c : pointer) {
        c = c == '.' ? '/' : c;
    }
    return nlohmann::json::json_pointer("/" + pointer);
}

}  // namespace

sessions::SessionPlan apply_suggestion(const sessions::SessionPlan& plan,
                                       const sessions::Suggestion& suggestion) {
    nlohmann::json document = nlohmann::json::parse(sessions::plan_to_json(plan));
    try {
        nlohmann::json& field = document.at(pointer_of(suggestion.field));
        if (!field.is_number()) {
            throw sessions::PlanError(suggestion.field, "is not a number the suggestion can set");
        }
        // Repetitions and other counts stay integers.
        if (field.is_number_integer()) {
            field = static_cast<long long>(std::llround(suggestion.suggested));
        } else {
            field = suggestion.suggested;
        }
    } catch (const nlohmann::json::exception&) {
        throw sessions::PlanError(suggestion.field, "the plan has no such field");
    }
    return sessions::parse_plan(document.dump());
}

}  // namespace talus::ui
