#include "talus/sessions/patient.hpp"

namespace talus::sessions {

std::string_view side_name(Side side) {
    return side == Side::kLeft ? "left" : "right";
}

std::optional<Side> side_from_name(std::string_view name) {
    if (name == "left") {
        return Side::kLeft;
    }
    if (name == "right") {
        return Side::kRight;
    }
    return std::nullopt;
}

}  // namespace talus::sessions
