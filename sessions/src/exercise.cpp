#include "talus/sessions/exercise.hpp"

#include <array>
#include <utility>

namespace talus::sessions {
namespace {

constexpr std::array<std::pair<Movement, std::string_view>, 5> kMovementNames{{
    {Movement::kDorsiflexion, "dorsiflexion"},
    {Movement::kEversion, "eversion"},
    {Movement::kAbduction, "abduction"},
    {Movement::kCircumduction, "circumduction"},
    {Movement::kKeyframes, "keyframes"},
}};

constexpr std::array<std::pair<MotionProfile, std::string_view>, 3> kProfileNames{{
    {MotionProfile::kMinimumJerk, "minimum-jerk"},
    {MotionProfile::kCosine, "cosine"},
    {MotionProfile::kTrapezoid, "trapezoid"},
}};

}  // namespace

std::string_view movement_name(Movement movement) {
    for (const auto& [value, name] : kMovementNames) {
        if (value == movement) {
            return name;
        }
    }
    return "unknown";
}

std::optional<Movement> movement_from_name(std::string_view name) {
    for (const auto& [value, known] : kMovementNames) {
        if (known == name) {
            return value;
        }
    }
    return std::nullopt;
}

std::string_view profile_name(MotionProfile profile) {
    for (const auto& [value, name] : kProfileNames) {
        if (value == profile) {
            return name;
        }
    }
    return "unknown";
}

std::optional<MotionProfile> profile_from_name(std::string_view name) {
    for (const auto& [value, known] : kProfileNames) {
        if (known == name) {
            return value;
        }
    }
    return std::nullopt;
}

}  // namespace talus::sessions
