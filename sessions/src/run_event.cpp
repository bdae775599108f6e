#include "talus/sessions/run_event.hpp"

#include <array>
#include <utility>

namespace talus::sessions {
namespace {

constexpr std::array<std::pair<EventKind, std::string_view>, 6> kEventNames{{
    {EventKind::kPause, "pause"},
    {EventKind::kResume, "resume"},
    {EventKind::kStop, "stop"},
    {EventKind::kEmergencyStop, "emergency_stop"},
    {EventKind::kFault, "fault"},
    {EventKind::kNote, "note"},
}};

}  // namespace

std::string_view event_kind_name(EventKind kind) {
    for (const auto& [value, name] : kEventNames) {
        if (value == kind) {
            return name;
        }
    }
    return "unknown";
}

std::optional<EventKind> event_kind_from_name(std::string_view name) {
    for (const auto& [value, known] : kEventNames) {
        if (known == name) {
            return value;
        }
    }
    return std::nullopt;
}

}  // namespace talus::sessions
