#include "talus/kinematics/device_profile_json.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <new>
#include <set>
#include <sstream>
#include <system_error>

#include "talus/kinematics/json_reader.hpp"
#include "talus/kinematics/pose.hpp"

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
                                         "load_cases",
                                         "component_masses_kg",
                                         "ankle_axis_height_m",
                                         "ankle_shift_max_m",
                                         "notes"};
const std::array<const char*, 3> kRomFields{"abduction_deg", "dorsiflexion_deg", "eversion_deg"};
/// Per-axis objects in load_cases name the movements as rom does, without the unit (kAxisNames).
constexpr const std::array<const char*, 3>& kAxisFields = kAxisNames;
const std::array<const char*, 11> kLoadCaseFields{"foot_plate_x_m",
                                                  "foot_plate_y_m",
                                                  "foot_plate_height_m",
                                                  "support_load_n",
                                                  "platform_weight_n",
                                                  "platform_centre_of_mass_m",
                                                  "foot_weight_n",
                                                  "foot_centre_of_mass_m",
                                                  "mobilisation_force_n",
                                                  "mobilisation_lever_arm_m",
                                                  "passive_stiffness_n_m_per_rad"};
/// More components than any device has: a bound, so that a file cannot hold a million names.
constexpr std::size_t kMaxComponents = 100;

/// A profile is a page of numbers: far smaller bounds than a plan's.
constexpr JsonLimits kProfileJsonLimits{64, 1024 * 1024, 10'000};

/// Where a number must lie; `open_min` excludes the minimum itself (a length of zero is no length).
struct NumberRange {
    double min;
    double max;
    bool open_min;
    const char* unit;
    bool contains(double value) const {
        return std::isfinite(value) && (open_min ? value > min : value >= min) && value <= max;
    }
    std::string text() const {
        std::ostringstream out;
        out << (open_min ? "(" : "[") << min << ", " << max << "] " << unit;
        return out.str();
    }
};

constexpr NumberRange kRadius_m{0.0, kMaxProfileLength_m, true, "m"};
constexpr NumberRange kLength_m{0.0, kMaxProfileLength_m, true, "m"};
constexpr NumberRange kSpeed_m_s{0.0, kMaxActuatorSpeed_m_s, true, "m/s"};
constexpr NumberRange kForce_n{0.0, kMaxActuatorForce_n, true, "N"};
constexpr NumberRange kJointLimit_deg{0.0, 180.0, true, "degrees"};
constexpr NumberRange kRomAngle_deg{-kMaxProfileAngle_deg, kMaxProfileAngle_deg, false, "degrees"};
constexpr NumberRange kPlatformCoordinate_m{-kMaxLoadPointDistance_m, kMaxLoadPointDistance_m, false, "m"};
constexpr NumberRange kWeight_n{0.0, kMaxWeight_n, false, "N"};
constexpr NumberRange kLeverArm_m{0.0, kMaxLoadPointDistance_m, true, "m"};
constexpr NumberRange kStiffness_n_m_per_rad{0.0, kMaxStiffness_n_m_per_rad, false, "N m/rad"};
constexpr NumberRange kAnkleAxisHeight_m{0.0, kMaxAnkleAxisHeight_m, true, "m"};
constexpr NumberRange kAnkleShift_m{0.0, kMaxAnkleShift_m, true, "m"};
constexpr NumberRange kComponentMass_kg{0.0, kMaxComponentMass_kg, true, "kg"};

std::string format_number(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

void require_in(double value, const NumberRange& range, const std::string& field) {
    if (!range.contains(value)) {
        throw ProfileError(
            field, "field '" + field + "' must be in " + range.text() + ", got " + format_number(value));
    }
}

double finite_number(const json& object, const std::string& field) {
    const json& value = object.at(field);
    if (!value.is_number()) {
        throw ProfileError(field,
                           "field '" + field + "' must be a number, got " + describe_json_value(value));
    }
    return value.get<double>();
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
        throw ProfileError(
            path, "field '" + path + "' must be [min_deg, max_deg], got " + describe_json_value(pair));
    }
    return AngleRange{pair[0].get<double>(), pair[1].get<double>()};
}

RangeOfMotion parse_rom(const json& rom) {
    if (!rom.is_object()) {
        throw ProfileError("rom", "field 'rom' must be an object, got " + describe_json_value(rom));
    }
    for (const auto& [key, value] : rom.items()) {
        if (std::find(kRomFields.begin(), kRomFields.end(), key) == kRomFields.end()) {
            throw ProfileError("rom." + json_text_excerpt(key),
                               "unknown field 'rom." + json_text_excerpt(key) +
                                   "' (known: abduction_deg, dorsiflexion_deg, "
                                   "eversion_deg)");
        }
    }
    return {parse_range(rom, "abduction_deg"), parse_range(rom, "dorsiflexion_deg"),
            parse_range(rom, "eversion_deg")};
}

void require_rom(const RangeOfMotion& rom) {
    for (int axis = 0; axis < 3; ++axis) {
        const std::string path = std::string("rom.") + kRomFields[axis];
        const AngleRange& range = rom.axis(axis);
        require_in(range.min_deg, kRomAngle_deg, path + "[0]");
        require_in(range.max_deg, kRomAngle_deg, path + "[1]");
        if (range.min_deg > range.max_deg) {
            throw ProfileError(path, "field '" + path + "' must have min <= max, got [" +
                                         format_number(range.min_deg) + ", " + format_number(range.max_deg) +
                                         "]");
        }
    }
}

void require_known_fields(const json& object, const std::string& path, const char* const* begin,
                          const char* const* end) {
    for (const auto& item : object.items()) {
        // Not a structured binding: clang 14 (the fuzz build's) cannot capture one in a lambda.
        const std::string& key = item.key();
        if (std::find_if(begin, end, [&](const char* known) { return key == known; }) == end) {
            std::string known_list;
            for (auto field = begin; field != end; ++field) {
                known_list += (field == begin ? "" : ", ") + std::string(*field);
            }
            throw ProfileError(
                path + "." + json_text_excerpt(key),
                "unknown field '" + path + "." + json_text_excerpt(key) + "' (known: " + known_list + ")");
        }
    }
}

const json& required_member(const json& object, const std::string& path, const std::string& field) {
    if (!object.contains(field)) {
        throw ProfileError(path + "." + field, "missing required field '" + path + "." + field + "'");
    }
    return object.at(field);
}

double number_member(const json& object, const std::string& path, const std::string& field) {
    const json& value = required_member(object, path, field);
    if (!value.is_number()) {
        throw ProfileError(path + "." + field, "field '" + path + "." + field + "' must be a number, got " +
                                                   describe_json_value(value));
    }
    return value.get<double>();
}

/// [a, b] or [x, y, z]: exactly `count` numbers.
template <std::size_t count>
std::array<double, count> numbers_member(const json& object, const std::string& path,
                                         const std::string& field, const char* shape) {
    const json& value = required_member(object, path, field);
    const bool numbers =
        value.is_array() && value.size() == count &&
        std::all_of(value.begin(), value.end(), [](const json& item) { return item.is_number(); });
    if (!numbers) {
        throw ProfileError(path + "." + field, "field '" + path + "." + field + "' must be " + shape +
                                                   ", got " + describe_json_value(value));
    }
    std::array<double, count> out{};
    for (std::size_t i = 0; i < count; ++i) {
        out[i] = value[i].get<double>();
    }
    return out;
}

PerAxis per_axis_member(const json& object, const std::string& path, const std::string& field) {
    const std::string inner = path + "." + field;
    const json& value = required_member(object, path, field);
    if (!value.is_object()) {
        throw ProfileError(inner, "field '" + inner +
                                      "' must be an object {\"abduction\": a, \"dorsiflexion\": d, "
                                      "\"eversion\": e}, got " +
                                      describe_json_value(value));
    }
    require_known_fields(value, inner, kAxisFields.data(), kAxisFields.data() + kAxisFields.size());
    PerAxis out{};
    for (std::size_t axis = 0; axis < 3; ++axis) {
        out[axis] = number_member(value, inner, kAxisFields[axis]);
    }
    return out;
}

LoadCases parse_load_cases(const json& object) {
    const std::string path = "load_cases";
    if (!object.is_object()) {
        throw ProfileError(path, "field 'load_cases' must be an object, got " + describe_json_value(object));
    }
    require_known_fields(object, path, kLoadCaseFields.data(),
                         kLoadCaseFields.data() + kLoadCaseFields.size());
    LoadCases cases;
    const auto x = numbers_member<2>(object, path, "foot_plate_x_m", "[toe_x_m, heel_x_m]");
    const auto y = numbers_member<2>(object, path, "foot_plate_y_m", "[min_y_m, max_y_m]");
    cases.foot_plate = FootPlate{x[0], x[1], y[0], y[1], number_member(object, path, "foot_plate_height_m")};
    cases.support_load_n = number_member(object, path, "support_load_n");
    cases.platform_weight_n = number_member(object, path, "platform_weight_n");
    cases.platform_centre_of_mass_m =
        numbers_member<3>(object, path, "platform_centre_of_mass_m", "[x_m, y_m, z_m]");
    cases.foot_weight_n = number_member(object, path, "foot_weight_n");
    cases.foot_centre_of_mass_m = numbers_member<3>(object, path, "foot_centre_of_mass_m", "[x_m, y_m, z_m]");
    cases.mobilisation_force_n = number_member(object, path, "mobilisation_force_n");
    cases.mobilisation_lever_arm_m = per_axis_member(object, path, "mobilisation_lever_arm_m");
    cases.passive_stiffness_n_m_per_rad = per_axis_member(object, path, "passive_stiffness_n_m_per_rad");
    return cases;
}

std::map<std::string, double> parse_component_masses(const json& object) {
    const std::string path = "component_masses_kg";
    if (!object.is_object() || object.empty()) {
        throw ProfileError(path,
                           "field 'component_masses_kg' must be a non-empty object {\"component\": kg, "
                           "...}, got " +
                               describe_json_value(object));
    }
    if (object.size() > kMaxComponents) {
        throw ProfileError(path, "field 'component_masses_kg' names " + std::to_string(object.size()) +
                                     " components, more than " + std::to_string(kMaxComponents));
    }
    std::map<std::string, double> masses;
    for (const auto& [name, value] : object.items()) {
        const std::string field = path + "." + json_text_excerpt(name);
        if (name.empty()) {
            throw ProfileError(path, "field 'component_masses_kg' has a component with an empty name");
        }
        if (!value.is_number()) {
            throw ProfileError(
                field, "field '" + field + "' must be a number (kg), got " + describe_json_value(value));
        }
        masses[name] = value.get<double>();
    }
    return masses;
}

void require_point(const PlatformPoint& point, const std::string& field) {
    for (std::size_t i = 0; i < point.size(); ++i) {
        require_in(point[i], kPlatformCoordinate_m, field + "[" + std::to_string(i) + "]");
    }
}

void require_load_cases(const LoadCases& cases) {
    const std::string path = "load_cases.";
    const FootPlate& plate = cases.foot_plate;
    require_in(plate.x_min_m, kPlatformCoordinate_m, path + "foot_plate_x_m[0]");
    require_in(plate.x_max_m, kPlatformCoordinate_m, path + "foot_plate_x_m[1]");
    require_in(plate.y_min_m, kPlatformCoordinate_m, path + "foot_plate_y_m[0]");
    require_in(plate.y_max_m, kPlatformCoordinate_m, path + "foot_plate_y_m[1]");
    require_in(plate.surface_height_m, kPlatformCoordinate_m, path + "foot_plate_height_m");
    if (!(plate.x_min_m < plate.x_max_m) || !(plate.y_min_m < plate.y_max_m)) {
        const bool x_wrong = !(plate.x_min_m < plate.x_max_m);
        const std::string field = path + (x_wrong ? "foot_plate_x_m" : "foot_plate_y_m");
        throw ProfileError(field, "field '" + field + "' must have its first number below its second, got [" +
                                      format_number(x_wrong ? plate.x_min_m : plate.y_min_m) + ", " +
                                      format_number(x_wrong ? plate.x_max_m : plate.y_max_m) + "]");
    }
    require_in(cases.support_load_n, kForce_n, path + "support_load_n");
    require_in(cases.platform_weight_n, kWeight_n, path + "platform_weight_n");
    require_point(cases.platform_centre_of_mass_m, path + "platform_centre_of_mass_m");
    require_in(cases.foot_weight_n, kWeight_n, path + "foot_weight_n");
    require_point(cases.foot_centre_of_mass_m, path + "foot_centre_of_mass_m");
    require_in(cases.mobilisation_force_n, kForce_n, path + "mobilisation_force_n");
    for (std::size_t axis = 0; axis < 3; ++axis) {
        require_in(cases.mobilisation_lever_arm_m[axis], kLeverArm_m,
                   path + "mobilisation_lever_arm_m." + kAxisFields[axis]);
        require_in(cases.passive_stiffness_n_m_per_rad[axis], kStiffness_n_m_per_rad,
                   path + "passive_stiffness_n_m_per_rad." + kAxisFields[axis]);
    }
}

void require_component_masses(const std::map<std::string, double>& masses) {
    if (masses.empty() || masses.size() > kMaxComponents) {
        throw ProfileError("component_masses_kg", "field 'component_masses_kg' must name 1 to " +
                                                      std::to_string(kMaxComponents) + " components");
    }
    for (const auto& [name, mass] : masses) {
        if (name.empty()) {
            throw ProfileError("component_masses_kg",
                               "field 'component_masses_kg' has a component with an empty name");
        }
        require_in(mass, kComponentMass_kg, "component_masses_kg." + json_text_excerpt(name));
    }
}

DeviceProfile profile_from_json(const json& document) {
    if (!document.is_object()) {
        throw ProfileError("",
                           "a device profile must be a JSON object, got " + describe_json_value(document));
    }
    for (const auto& [key, value] : document.items()) {
        if (!kKnownFields.contains(key)) {
            throw ProfileError(json_text_excerpt(key), "unknown field '" + json_text_excerpt(key) + "'");
        }
    }
    DeviceProfile profile;
    if (!document.contains("name")) {
        throw ProfileError("name", "missing required field 'name'");
    }
    if (!document.at("name").is_string() || document.at("name").get<std::string>().empty()) {
        throw ProfileError("name", "field 'name' must be a non-empty string");
    }
    if (document.contains("notes") && !document.at("notes").is_string()) {
        throw ProfileError(
            "notes", "field 'notes' must be a string, got " + describe_json_value(document.at("notes")));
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
    profile.universal_joint_max_deg =
        optional_number(document, "universal_joint_max_deg").value_or(kDefaultJointMaxDeg);
    profile.spherical_joint_max_deg =
        optional_number(document, "spherical_joint_max_deg").value_or(kDefaultJointMaxDeg);
    if (document.contains("rom")) {
        profile.rom = parse_rom(document.at("rom"));
    }
    if (document.contains("load_cases")) {
        profile.load_cases = parse_load_cases(document.at("load_cases"));
    }
    if (document.contains("component_masses_kg")) {
        profile.component_masses_kg = parse_component_masses(document.at("component_masses_kg"));
    }
    profile.ankle_axis_height_m = optional_number(document, "ankle_axis_height_m");
    profile.ankle_shift_max_m = optional_number(document, "ankle_shift_max_m");
    validate_device_profile(profile);
    // Last, so that a value out of range is named first: without a speed limit neither a plan nor a
    // setpoint could be checked for speed, and no default speed is safe for every device.
    if (!profile.max_actuator_speed_m_s) {
        throw ProfileError("max_actuator_speed_m_s",
                           "missing required field 'max_actuator_speed_m_s' (the actuators' speed limit in "
                           "m/s, which every plan and every setpoint is checked against)");
    }
    return profile;
}

json per_axis_json(const PerAxis& values) {
    json out;
    for (std::size_t axis = 0; axis < 3; ++axis) {
        out[kAxisFields[axis]] = values[axis];
    }
    return out;
}

json load_cases_json(const LoadCases& cases) {
    const FootPlate& plate = cases.foot_plate;
    return {{"foot_plate_x_m", {plate.x_min_m, plate.x_max_m}},
            {"foot_plate_y_m", {plate.y_min_m, plate.y_max_m}},
            {"foot_plate_height_m", plate.surface_height_m},
            {"support_load_n", cases.support_load_n},
            {"platform_weight_n", cases.platform_weight_n},
            {"platform_centre_of_mass_m", cases.platform_centre_of_mass_m},
            {"foot_weight_n", cases.foot_weight_n},
            {"foot_centre_of_mass_m", cases.foot_centre_of_mass_m},
            {"mobilisation_force_n", cases.mobilisation_force_n},
            {"mobilisation_lever_arm_m", per_axis_json(cases.mobilisation_lever_arm_m)},
            {"passive_stiffness_n_m_per_rad", per_axis_json(cases.passive_stiffness_n_m_per_rad)}};
}

}  // namespace

void validate_device_profile(const DeviceProfile& profile) {
    require_in(profile.base_radius_m, kRadius_m, "base_radius_m");
    require_in(profile.platform_radius_m, kRadius_m, "platform_radius_m");
    require_in(profile.stroke_min_m, kLength_m, "stroke_min_m");
    require_in(profile.stroke_max_m, kLength_m, "stroke_max_m");
    require_in(profile.pivot_height_m, kLength_m, "pivot_height_m");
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
                           "field 'platform_joint_offset_deg' must be within (-60, 60) degrees, got " +
                               format_number(profile.platform_joint_offset_deg));
    }
    if (profile.max_actuator_speed_m_s) {
        require_in(*profile.max_actuator_speed_m_s, kSpeed_m_s, "max_actuator_speed_m_s");
    }
    if (profile.max_actuator_force_n) {
        require_in(*profile.max_actuator_force_n, kForce_n, "max_actuator_force_n");
    }
    if (profile.universal_joint_max_deg) {
        require_in(*profile.universal_joint_max_deg, kJointLimit_deg, "universal_joint_max_deg");
    }
    if (profile.spherical_joint_max_deg) {
        require_in(*profile.spherical_joint_max_deg, kJointLimit_deg, "spherical_joint_max_deg");
    }
    if (profile.rom) {
        require_rom(*profile.rom);
    }
    if (profile.load_cases) {
        require_load_cases(*profile.load_cases);
    }
    if (profile.component_masses_kg) {
        require_component_masses(*profile.component_masses_kg);
    }
    if (profile.ankle_axis_height_m) {
        require_in(*profile.ankle_axis_height_m, kAnkleAxisHeight_m, "ankle_axis_height_m");
    }
    if (profile.ankle_shift_max_m) {
        require_in(*profile.ankle_shift_max_m, kAnkleShift_m, "ankle_shift_max_m");
    }
}

DeviceProfile parse_device_profile(std::string_view json_text) {
    json document;
    try {
        document = parse_strict(json_text, kProfileJsonLimits);
    } catch (const JsonReadError& error) {
        if (error.path().empty()) {
            throw ProfileError("", error.what());
        }
        throw ProfileError(error.path(), "field '" + error.path() + "' " + error.what());
    }
    try {
        return profile_from_json(document);
    } catch (const ProfileError&) {
        throw;
    } catch (const std::exception&) {
        // Every access above is checked first; this is the boundary that keeps library words out anyway.
        throw ProfileError("", "the device profile could not be read");
    }
}

DeviceProfile load_device_profile(const std::filesystem::path& file) {
    const auto named = [&](const std::string& message) {
        return "device profile '" + file.string() + "': " + message;
    };
    std::error_code size_error;
    const auto size = std::filesystem::file_size(file, size_error);
    if (!size_error && size > kProfileJsonLimits.max_bytes) {
        throw ProfileError(
            "", named("is " + std::to_string(size) + " bytes long, more than the " +
                      std::to_string(kProfileJsonLimits.max_bytes) + " bytes a device profile may have"));
    }
    std::ifstream stream(file, std::ios::binary);
    if (!stream) {
        throw ProfileError("", "cannot read device profile '" + file.string() + "'");
    }
    std::ostringstream text;
    text << stream.rdbuf();
    if (stream.bad()) {
        throw ProfileError("", "cannot read device profile '" + file.string() + "'");
    }
    try {
        return parse_device_profile(text.str());
    } catch (const ProfileError& error) {
        throw ProfileError(error.field(), named(error.what()));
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
    put("ankle_axis_height_m", profile.ankle_axis_height_m);
    put("ankle_shift_max_m", profile.ankle_shift_max_m);
    if (profile.rom) {
        for (int axis = 0; axis < 3; ++axis) {
            const AngleRange& range = profile.rom->axis(axis);
            document["rom"][kRomFields[axis]] = {range.min_deg, range.max_deg};
        }
    }
    if (profile.load_cases) {
        document["load_cases"] = load_cases_json(*profile.load_cases);
    }
    if (profile.component_masses_kg) {
        document["component_masses_kg"] = *profile.component_masses_kg;
    }
    return document.dump(2);
}

}  // namespace talus::kinematics
