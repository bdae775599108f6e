#pragma once
// Which foot stands on the platform, and how the clinical angles of that foot map to the platform's own.
//
// The platform frame (docs/foot-side.md): z up from the base through the pivot, x along the foot from the
// toes to the heel (the toes point toward -x), y = z × x, to the patient's right. In it the platform turns
// by (psi, theta, phi) about z, y and x (pose.hpp). Turned by +theta the toes rise: dorsiflexion for either
// foot. Turned by +phi the sole faces +y, the patient's right: outward (eversion) for a right foot, inward
// (inversion) for a left one. Turned by +psi the toes swing toward -y, the patient's left: inward
// (adduction) for a right foot, outward (abduction) for a left one.
//
// A plan and an assessment speak of the foot (abduction, dorsiflexion, eversion, each positive outward or
// up); the mechanism, the validator's workspace checks, the streamer and the limiter speak of the platform.
// The two differ by a sign per axis, and the signs of the two feet differ by the mirror through the foot's
// long axis (the x-z plane), which flips psi and phi and keeps theta. No single sign choice could be right
// for both feet, and none is the identity for either: a right-handed frame makes one or three of the
// clinical directions negative, never none.
#include <array>
#include <optional>
#include <string_view>

#include "talus/kinematics/device_profile.hpp"
#include "talus/kinematics/enum_names.hpp"
#include "talus/kinematics/pose.hpp"

namespace talus::kinematics {

enum class FootSide { kLeft, kRight };

/// Both feet, for what a device must do whichever foot it carries.
inline constexpr std::array<FootSide, 2> kBothFeet{FootSide::kRight, FootSide::kLeft};

inline constexpr EnumNames<FootSide, 2> kFootSideNames{
    {{{FootSide::kLeft, "left"}, {FootSide::kRight, "right"}}}};

/// The sign that turns the foot's angle on each axis (Axis order: abduction, dorsiflexion, eversion) into
/// the platform's: platform angle = sign × clinical angle.
inline Angles clinical_to_platform_signs(FootSide side) {
    return side == FootSide::kRight ? Angles(-1.0, 1.0, 1.0) : Angles(1.0, 1.0, -1.0);
}

/// The platform's (psi, theta, phi) for the foot's (abduction, dorsiflexion, eversion).
inline Angles platform_angles(const Angles& clinical_rad, FootSide side) {
    return clinical_rad.cwiseProduct(clinical_to_platform_signs(side));
}

/// The foot's (abduction, dorsiflexion, eversion) for the platform's (psi, theta, phi). The mapping is its
/// own inverse.
inline Angles clinical_angles(const Angles& platform_rad, FootSide side) {
    return platform_angles(platform_rad, side);
}

/// A clinical range as the range of the platform's angles it covers on this foot (a negated axis swaps its
/// ends).
RangeOfMotion platform_range(const RangeOfMotion& clinical, FootSide side);
/// The foot's range for a range of the platform's angles (the same mirror the other way).
inline RangeOfMotion clinical_range(const RangeOfMotion& platform, FootSide side) {
    return platform_range(platform, side);
}

}  // namespace talus::kinematics
