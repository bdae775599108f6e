// Device profiles: any bytes either parse or fail with a ProfileError; a profile that parses is written back
// by device_profile_to_json to text that parses to the same profile, and writing it again gives the same
// text.
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include "fuzz_check.hpp"
#include "talus/kinematics/device_profile_json.hpp"

namespace {

using namespace talus::kinematics;
constexpr std::string_view kHarness = "profile_parser";

/// The first field where two profiles differ, as "field: a != b"; empty when they are equal.
class ProfileDifference {
  public:
    std::string between(const DeviceProfile& a, const DeviceProfile& b) {
        if (a.name != b.name) {
            first_ = "name: " + talus::fuzz::quoted(a.name) + " != " + talus::fuzz::quoted(b.name);
        }
        number("base_radius_m", a.base_radius_m, b.base_radius_m);
        number("platform_radius_m", a.platform_radius_m, b.platform_radius_m);
        number("stroke_min_m", a.stroke_min_m, b.stroke_min_m);
        number("stroke_max_m", a.stroke_max_m, b.stroke_max_m);
        number("pivot_height_m", a.pivot_height_m, b.pivot_height_m);
        number("platform_joint_offset_deg", a.platform_joint_offset_deg, b.platform_joint_offset_deg);
        optional("max_actuator_speed_m_s", a.max_actuator_speed_m_s, b.max_actuator_speed_m_s);
        optional("max_actuator_force_n", a.max_actuator_force_n, b.max_actuator_force_n);
        optional("universal_joint_max_deg", a.universal_joint_max_deg, b.universal_joint_max_deg);
        optional("spherical_joint_max_deg", a.spherical_joint_max_deg, b.spherical_joint_max_deg);
        optional("ankle_axis_height_m", a.ankle_axis_height_m, b.ankle_axis_height_m);
        optional("ankle_shift_max_m", a.ankle_shift_max_m, b.ankle_shift_max_m);
        number("rom present", a.rom.has_value(), b.rom.has_value());
        if (a.rom && b.rom) {
            const char* axes[] = {"rom.abduction_deg", "rom.dorsiflexion_deg", "rom.eversion_deg"};
            for (int axis = 0; axis < 3; ++axis) {
                number(std::string(axes[axis]) + "[0]", a.rom->axis(axis).min_deg, b.rom->axis(axis).min_deg);
                number(std::string(axes[axis]) + "[1]", a.rom->axis(axis).max_deg, b.rom->axis(axis).max_deg);
            }
        }
        number("load_cases present", a.load_cases.has_value(), b.load_cases.has_value());
        if (a.load_cases && b.load_cases) {
            load_cases(*a.load_cases, *b.load_cases);
        }
        number("component_masses_kg present", a.component_masses_kg.has_value(),
               b.component_masses_kg.has_value());
        if (a.component_masses_kg && b.component_masses_kg) {
            number("component_masses_kg size", a.component_masses_kg->size(), b.component_masses_kg->size());
            for (const auto& [name, mass] : *a.component_masses_kg) {
                const auto other = b.component_masses_kg->find(name);
                if (other == b.component_masses_kg->end()) {
                    number("component_masses_kg." + name + " present", true, false);
                } else {
                    number("component_masses_kg." + name, mass, other->second);
                }
            }
        }
        return first_;
    }

  private:
    void load_cases(const LoadCases& a, const LoadCases& b) {
        const FootPlate& pa = a.foot_plate;
        const FootPlate& pb = b.foot_plate;
        number("load_cases.foot_plate_x_m[0]", pa.x_min_m, pb.x_min_m);
        number("load_cases.foot_plate_x_m[1]", pa.x_max_m, pb.x_max_m);
        number("load_cases.foot_plate_y_m[0]", pa.y_min_m, pb.y_min_m);
        number("load_cases.foot_plate_y_m[1]", pa.y_max_m, pb.y_max_m);
        number("load_cases.foot_plate_height_m", pa.surface_height_m, pb.surface_height_m);
        number("load_cases.support_load_n", a.support_load_n, b.support_load_n);
        number("load_cases.platform_weight_n", a.platform_weight_n, b.platform_weight_n);
        number("load_cases.foot_weight_n", a.foot_weight_n, b.foot_weight_n);
        number("load_cases.mobilisation_force_n", a.mobilisation_force_n, b.mobilisation_force_n);
        for (std::size_t i = 0; i < 3; ++i) {
            const std::string at = "[" + std::to_string(i) + "]";
            number("load_cases.platform_centre_of_mass_m" + at, a.platform_centre_of_mass_m[i],
                   b.platform_centre_of_mass_m[i]);
            number("load_cases.foot_centre_of_mass_m" + at, a.foot_centre_of_mass_m[i],
                   b.foot_centre_of_mass_m[i]);
            number("load_cases.mobilisation_lever_arm_m" + at, a.mobilisation_lever_arm_m[i],
                   b.mobilisation_lever_arm_m[i]);
            number("load_cases.passive_stiffness_n_m_per_rad" + at, a.passive_stiffness_n_m_per_rad[i],
                   b.passive_stiffness_n_m_per_rad[i]);
        }
    }

    template <class Number>
    void number(const std::string& field, Number a, Number b) {
        if (first_.empty() && !(a == b)) {
            std::ostringstream out;
            out.precision(17);
            out << field << ": " << a << " != " << b;
            first_ = out.str();
        }
    }
    void optional(const std::string& field, const std::optional<double>& a, const std::optional<double>& b) {
        number(field + " present", a.has_value(), b.has_value());
        if (a && b) {
            number(field, *a, *b);
        }
    }

    std::string first_;
};

std::optional<DeviceProfile> parse_or_refuse(std::string_view text) {
    try {
        return parse_device_profile(text);
    } catch (const ProfileError& error) {
#ifdef TALUS_FUZZ_CHECK_MESSAGES
        talus::fuzz::require(!talus::fuzz::has_raw_library_text(error.what()), kHarness, [&] {
            return std::string("the ProfileError shows library text: ") + error.what();
        });
#endif
        return std::nullopt;
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const std::optional<DeviceProfile> profile = parse_or_refuse(text);
    if (!profile) {
        return 0;
    }
    const std::string written = device_profile_to_json(*profile);
    DeviceProfile reread;
    try {
        reread = parse_device_profile(written);
    } catch (const ProfileError& error) {
        talus::fuzz::fail(kHarness,
                          std::string("device_profile_to_json wrote a profile the parser refuses: ") +
                              error.what() + "\n" + written);
    }
    const std::string difference = ProfileDifference().between(*profile, reread);
    talus::fuzz::require(difference.empty(), kHarness,
                         [&] { return "the round trip changed the profile: " + difference; });
    talus::fuzz::require(device_profile_to_json(reread) == written, kHarness, [&] {
        return "device_profile_to_json wrote the re-read profile differently:\n" + written;
    });
    return 0;
}
