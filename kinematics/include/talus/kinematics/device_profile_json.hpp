#pragma once
// Device profiles as JSON files (resources/devices/*.json). Required: name, base_radius_m,
// platform_radius_m, stroke_min_m, stroke_max_m, pivot_height_m and max_actuator_speed_m_s (the speed every
// plan and setpoint is checked against: a file without it is refused). Optional: platform_joint_offset_deg
// (0), max_actuator_force_n, universal_joint_max_deg and spherical_joint_max_deg (90 when absent: beyond it
// a leg would pass through the base or the platform), notes and rom {"abduction_deg": [lo, hi],
// "dorsiflexion_deg": [lo, hi], "eversion_deg": [lo, hi]} (the paper's range when absent), load_cases (every
// field of it required: foot_plate_x_m [toe, heel], foot_plate_y_m, foot_plate_height_m, support_load_n,
// platform_weight_n, platform_centre_of_mass_m [x, y, z], foot_weight_n, foot_centre_of_mass_m,
// mobilisation_force_n, and mobilisation_lever_arm_m and passive_stiffness_n_m_per_rad as {"abduction",
// "dorsiflexion", "eversion"}; the documented defaults when absent, see docs/statics.md) and
// component_masses_kg {"name": kg, ...} (the device's mass stays unknown without it). Every number has
// a finite range (docs/plan-limits.md); the text is read by kinematics::parse_strict (no duplicate keys, at
// most 64 levels deep, at most 1 MiB).
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "talus/kinematics/device_profile.hpp"

namespace talus::kinematics {

/// The ranges a profile's numbers must lie in (documented in docs/plan-limits.md).
inline constexpr double kMaxProfileLength_m = 2.0;       // radii, strokes, pivot height: (0, 2] m
inline constexpr double kMaxActuatorSpeed_m_s = 1.0;     // (0, 1] m/s
inline constexpr double kMaxActuatorForce_n = 100000.0;  // (0, 1e5] N
inline constexpr double kMaxProfileAngle_deg = 90.0;     // the clinical range's ends: [-90, 90] degrees
// load_cases (load_cases.hpp, docs/statics.md):
inline constexpr double kMaxLoadPointDistance_m = 1.0;  // plate, centres of mass: [-1, 1] m per coordinate
inline constexpr double kMaxWeight_n = 10000.0;         // platform and foot weight: [0, 1e4] N
inline constexpr double kMaxStiffness_n_m_per_rad = 10000.0;  // passive stiffness: [0, 1e4] N m/rad
inline constexpr double kMaxAnkleAxisHeight_m = 0.3;    // ankle_axis_height_m: (0, 0.3] m above the plate
inline constexpr double kMaxAnkleShift_m = 0.5;         // ankle_shift_max_m: (0, 0.5] m
inline constexpr double kMaxComponentMass_kg = 1000.0;  // component_masses_kg: (0, 1000] kg each
/// The joint limit a profile file that states none gets: a leg bent further would pass through the base
/// (universal joint) or the platform (spherical joint).
inline constexpr double kDefaultJointMaxDeg = 90.0;

/// A profile that cannot be used; what() names the file (when there is one), the field and what is wrong.
class ProfileError : public std::runtime_error {
  public:
    ProfileError(std::string field, const std::string& message)
        : std::runtime_error(message), field_(std::move(field)) {}
    const std::string& field() const { return field_; }

  private:
    std::string field_;
};

/// Throws ProfileError, never anything else: field() names the field at fault ("" for the document).
DeviceProfile parse_device_profile(std::string_view json_text);
/// As parse_device_profile; every message starts "device profile 'FILE': ".
DeviceProfile load_device_profile(const std::filesystem::path& file);
/// The profile as the same JSON the parser reads (used to freeze a copy with every logged run).
std::string device_profile_to_json(const DeviceProfile& profile);
/// Throws ProfileError naming the field when a parsed or hand-built profile is not usable (every number
/// in its range). A hand-built profile may leave max_actuator_speed_m_s and the joint limits out (for
/// analysis); plan validation then refuses to check plans against it.
void validate_device_profile(const DeviceProfile& profile);

}  // namespace talus::kinematics
