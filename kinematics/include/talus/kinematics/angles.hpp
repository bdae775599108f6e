#pragma once
// Degrees at every interface, radians inside: these are the only two conversions.
#include <numbers>

namespace talus::kinematics {

constexpr double radians(double degrees) {
    return degrees * std::numbers::pi / 180.0;
}
constexpr double degrees(double radians) {
    return radians * 180.0 / std::numbers::pi;
}

}  // namespace talus::kinematics
