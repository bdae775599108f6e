#include "talus/sessions/run_record.hpp"

#include <array>
#include <utility>

namespace talus::sessions {
namespace {

constexpr std::array<std::pair<RunOutcome, std::string_view>, 4> kOutcomeNames{{
    {RunOutcome::kCompleted, "completed"},
    {RunOutcome::kStopped, "stopped"},
    {RunOutcome::kEmergencyStop, "emergency_stop"},
    {RunOutcome::kDeviceFault, "device_fault"},
}};

}  // namespace

std::string_view outcome_name(RunOutcome outcome) {
    for (const auto& [value, name] : kOutcomeNames) {
        if (value == outcome) {
            return name;
        }
    }
    return "unknown";
}

std::optional<RunOutcome> outcome_from_name(std::string_view name) {
    for (const auto& [value, known] : kOutcomeNames) {
        if (known == name) {
            return value;
        }
    }
    return std::nullopt;
}

}  // namespace talus::sessions
