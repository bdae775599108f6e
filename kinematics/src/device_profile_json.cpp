#include "talus/kinematics/device_profile_json.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

namespace talus::kinematics {
namespace {

using nlohmann::json;

const std::set<std::string> kKnownFields{"name",
                                         "base_radius_m",
                                         "platform_radius_m",
                                         "stroke_min_m",
                                         "stroke_max_m",
                                         "pivot_height_m",
                                         "platform_joint_offset_deg",
                                         "max_actuator_speed_m_s",
                                         "max_actuator_force_n",
                                         "universal_joint_max_deg",
                                         "spherical_joint_max_deg",
                                         "rom",
                                         "notes"};
const std::array<const char*, 3> kRomFields{"abduction_deg", "dorsiflexion_deg", "eversion_deg"};

double finite_number(const json& object, const std::string& field) {
    const json& value = object.at(field);
    if (!value.is_number()) {
        throw ProfileError(field, "field '" + field + "' must be a number, got " + value.dump());
    }
    const double number = value.get<double>();
    if (!std::isfinite(number)) {
        throw ProfileError(field, "field '" + field + "' must be finite");
    }
    return number;
}

double required_number(const json& object, const std::string& field) {
    if (!object.contains(field)) {
        throw ProfileError(field, "missing required field '" + field + "'");
    }
    return finite_number(object, field);
}

std::optional<double> optional_number(const json& object, const std::string& field) {
    if (!object.contains(field)) {
        return std::nullopt;
    }
    return finite_number(object, field);
}

AngleRange parse_range(const json& rom, const std::string& field) {
    const std::string path = "rom." + field;
    if (!rom.contains(field)) {
        throw ProfileError(path, "missing required field '" + path + "'");
    }
    const json& pair = rom.at(field);
    if (!pair.is_array() || pair.size() != 2 || !pair[0].is_number() || !pair[1].is_number()) {
        throw ProfileError(path, "field '" + path + "' must be [min_deg, max_deg], got " + pair.dump());
    }
    const AngleRange range{pair[0].get<double>(), pair[1].get<double>()};
    if (!std::isfinite(range.min_deg) || !std::isfinite(range.max_deg) || range.min_deg > range.max_deg) {
        throw ProfileError(path, "field '" + path + "' must be two finite numbers with min <= max");
    }
    return range;
}

RangeOfMotion parse_rom(const json& rom) {
    if (!rom.is_object()) {
        throw ProfileError("rom", "field 'rom' must be an object");
    }
    for (const auto& [key, value] : rom.items()) {
        if (std::find(kRomFields.begin(), kRomFields.end(), key) == kRomFields.end()) {
            throw ProfileError("rom." + key, "unknown field 'rom." + key +
                                                 "' (known: abduction_deg, dorsiflexion_deg, "
                                                 "eversion_deg)");
        }
    }
    return {parse_range(rom, "abduction_deg"), parse_range(rom, "dorsiflexion_deg"),
            parse_range(rom, "eversion_deg")};
}

void require_positive(double value, const std::string& field) {
    if (!std::isfinite(value) || value <= 0.0) {
        std::ostringstream message;
        message << "field '" << field << "' must be a positive finite number, got " << value;
        throw ProfileError(field, message.str());
    }
}

void require_angle_limit(const std::optional<double>& value_deg, const std::string& field) {
    if (value_deg && (!(*value_deg > 0.0) || *value_deg > 180.0)) {
        std::ostringstream message;
        message << "field '" << field << "' must be in (0, 180] degrees, got " << *value_deg;
        throw ProfileError(field, message.str());
    }
}

DeviceProfile profile_from_json(const json& document) {
    if (!document.is_object()) {
        throw ProfileError("", "a device profile must be a JSON object");
    }
    for (const auto& [key, value] : document.items()) {
        if (!kKnownFields.contains(key)) {
            throw ProfileError(key, "unknown field '" + key + "'");
        }
    }
    DeviceProfile profile;
    if (!document.contains("name")) {
        throw ProfileError("name", "missing required field 'name'");
    }
    if (!document.at("name").is_string() || document.at("name").get<std::string>().empty()) {
        throw ProfileError("name", "field 'name' must be a non-empty string");
    }
    profile.name = document.at("name").get<std::string>();
    profile.base_radius_m = required_number(document, "base_radius_m");
    profile.platform_radius_m = required_number(document, "platform_radius_m");
    profile.stroke_min_m = required_number(document, "stroke_min_m");
    profile.stroke_max_m = required_number(document, "stroke_max_m");
    profile.pivot_height_m = required_number(document, "pivot_height_m");
    profile.platform_joint_offset_deg = optional_number(document, "platform_joint_offset_deg").value_or(0.0);
    profile.max_actuator_speed_m_s = optional_number(document, "max_actuator_speed_m_s");
    profile.max_actuator_force_n = optional_number(document, "max_actuator_force_n");
    profile.universal_joint_max_deg = optional_number(document, "universal_joint_max_deg");
    profile.spherical_joint_max_deg = optional_number(document, "spherical_joint_max_deg");
    if (document.contains("rom")) {
        profile.rom = parse_rom(document.at("rom"));
    }
    validate_device_profile(profile);
    return profile;
}

}  // namespace

void validate_device_profile(const DeviceProfile& profile) {
    require_positive(profile.base_radius_m, "base_radius_m");
    require_positive(profile.platform_radius_m, "platform_radius_m");
    require_positive(profile.stroke_min_m, "stroke_min_m");
    require_positive(profile.stroke_max_m, "stroke_max_m");
    require_positive(profile.pivot_height_m, "pivot_height_m");
    if (profile.stroke_min_m >= profile.stroke_max_m) {
        std::ostringstream message;
        message << "field 'stroke_min_m' (" << profile.stroke_min_m << ") must be below 'stroke_max_m' ("
                << profile.stroke_max_m << ")";
        throw ProfileError("stroke_min_m", message.str());
    }
    if (!std::isfinite(profile.platform_joint_offset_deg) ||
        std::abs(profile.platform_joint_offset_deg) >= 60.0) {
        // Beyond +-60 degrees the platform joints pass the neighbouring base joints: another layout.
        throw ProfileError("platform_joint_offset_deg",
                           "field 'platform_joint_offset_deg' must be within (-60, 60)");
    }
    if (profile.max_actuator_speed_m_s) {
        require_positive(*profile.max_actuator_speed_m_s, "max_actuator_speed_m_s");
    }
    if (profile.max_actuator_force_n) {
        require_positive(*profile.max_actuator_force_n, "max_actuator_force_n");
    }
    require_angle_limit(profile.universal_joint_max_deg, "universal_joint_max_deg");
    require_angle_limit(profile.spherical_joint_max_deg, "spherical_joint_max_deg");
}

DeviceProfile parse_device_profile(std::string_view json_text) {
    json document;
    try {
        document = json::parse(json_text);
    } catch (const json::parse_error& error) {
        throw ProfileError("", std::string("not valid JSON: ") + error.what());
    }
    return profile_from_json(document);
}

DeviceProfile load_device_profile(const std::filesystem::path& file) {
    std::ifstream stream(file);
    if (!stream) {
        throw ProfileError("", "cannot read device profile '" + file.string() + "'");
    }
    std::ostringstream text;
    text << stream.rdbuf();
    try {
        return parse_device_profile(text.str());
    } catch (const ProfileError& error) {
        throw ProfileError(error.field(), "device profile '" + file.string() + "': " + error.what());
    }
}

std::string device_profile_to_json(const DeviceProfile& profile) {
    json document{{"name", profile.name},
                  {"base_radius_m", profile.base_radius_m},
                  {"platform_radius_m", profile.platform_radius_m},
                  {"stroke_min_m", profile.stroke_min_m},
                  {"stroke_max_m", profile.stroke_max_m},
                  {"pivot_height_m", profile.pivot_height_m},
                  {"platform_joint_offset_deg", profile.platform_joint_offset_deg}};
    auto put = [&](const char* field, const std::optional<double>& value) {
        if (value) {
            document[field] = *value;
        }
    };
    put("max_actuator_speed_m_s", profile.max_actuator_speed_m_s);
    put("max_actuator_force_n", profile.max_actuator_force_n);
    put("universal_joint_max_deg", profile.universal_joint_max_deg);
    put("spherical_joint_max_deg", profile.spherical_joint_max_deg);
    if (profile.rom) {
        for (int axis = 0; axis < 3; ++axis) {
            const AngleRange& range = profile.rom->axis(axis);
            document["rom"][kRomFields[axis]] = {range.min_deg, range.max_deg};
        }
    }
    return document.dump(2);
}

}  // namespace talus::kinematics
