#pragma once
// Device profiles as JSON files (resources/devices/*.json). Required: name, base_radius_m,
// platform_radius_m, stroke_min_m, stroke_max_m, pivot_height_m. Optional: platform_joint_offset_deg,
// max_actuator_speed_m_s, max_actuator_force_n, universal_joint_max_deg, spherical_joint_max_deg and
// rom {"abduction_deg": [lo, hi], "dorsiflexion_deg": [lo, hi], "eversion_deg": [lo, hi]}.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "talus/kinematics/device_profile.hpp"

namespace talus::kinematics {

/// A profile that cannot be used; what() names the file (when there is one), the field and what is wrong.
class ProfileError : public std::runtime_error {
  public:
    ProfileError(std::string field, const std::string& message)
        : std::runtime_error(message), field_(std::move(field)) {}
    const std::string& field() const { return field_; }

  private:
    std::string field_;
};

DeviceProfile parse_device_profile(std::string_view json_text);
DeviceProfile load_device_profile(const std::filesystem::path& file);
/// The profile as the same JSON the parser reads (used to freeze a copy with every logged run).
std::string device_profile_to_json(const DeviceProfile& profile);
/// Throws ProfileError naming the field when a parsed or hand-built profile is not usable.
void validate_device_profile(const DeviceProfile& profile);

}  // namespace talus::kinematics
