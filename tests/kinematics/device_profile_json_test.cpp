// Device profile files: the shipped ones load, and every malformed one is refused naming its field.
#include <gtest/gtest.h>

#include "random_mechanisms.hpp"
#include "talus/kinematics/device_profile_json.hpp"

namespace talus::kinematics {
namespace {

const std::string kValid = R"({"name": "t", "base_radius_m": 0.1, "platform_radius_m": 0.12,
  "stroke_min_m": 0.2, "stroke_max_m": 0.3, "pivot_height_m": 0.25)";

std::string field_refused(const std::string& json_text) {
    try {
        parse_device_profile(json_text);
    } catch (const ProfileError& error) {
        return error.field();
    }
    return "<accepted>";
}

TEST(DeviceProfileJson, ShippedProfilesLoad) {
    const DeviceProfile ours = testing::shipped_profile("default");
    EXPECT_GT(ours.platform_joint_offset_deg, 0.0);
    EXPECT_TRUE(ours.max_actuator_speed_m_s.has_value());
    const DeviceProfile paper = testing::shipped_profile("paper");
    EXPECT_DOUBLE_EQ(paper.stroke_min_m, 0.165);
    EXPECT_DOUBLE_EQ(paper.stroke_max_m, 0.265);
    EXPECT_DOUBLE_EQ(paper.platform_joint_offset_deg, 0.0);
}

TEST(DeviceProfileJson, OptionalFieldsHaveTheirDocumentedDefaults) {
    const DeviceProfile profile = parse_device_profile(kValid + "}");
    EXPECT_EQ(profile.platform_joint_offset_deg, 0.0);
    EXPECT_FALSE(profile.rom.has_value());
    EXPECT_EQ(profile.clinical_range().dorsiflexion.max_deg, 30.0);  // the paper's, said in the rom output
    EXPECT_FALSE(profile.universal_joint_max_deg.has_value());
}

TEST(DeviceProfileJson, RoundTripsThroughItsOwnJson) {
    const DeviceProfile original = testing::shipped_profile("default");
    const DeviceProfile copy = parse_device_profile(device_profile_to_json(original));
    EXPECT_EQ(copy.name, original.name);
    EXPECT_EQ(copy.base_radius_m, original.base_radius_m);
    EXPECT_EQ(copy.spherical_joint_max_deg, original.spherical_joint_max_deg);
    EXPECT_EQ(copy.rom->eversion.max_deg, original.rom->eversion.max_deg);
}

TEST(DeviceProfileJson, EveryMalformedFieldIsNamed) {
    EXPECT_EQ(field_refused("{\"name\": \"t\""), "");  // not JSON at all
    EXPECT_EQ(field_refused("[1, 2]"), "");
    EXPECT_EQ(field_refused(R"({"base_radius_m": 0.1})"), "name");
    EXPECT_EQ(field_refused(R"({"name": "", "base_radius_m": 0.1})"), "name");
    EXPECT_EQ(field_refused(R"({"name": "t"})"), "base_radius_m");
    EXPECT_EQ(field_refused(R"({"name": "t", "base_radius_m": "wide"})"), "base_radius_m");
    EXPECT_EQ(field_refused(R"({"name": "t", "base_radius_m": 0.1, "platform_radius_m": 0.1,
        "stroke_min_m": 0.2, "stroke_max_m": 0.3})"),
              "pivot_height_m");
    EXPECT_EQ(field_refused(R"({"name": "t", "base_radius_m": 0, "platform_radius_m": 0.12,
        "stroke_min_m": 0.2, "stroke_max_m": 0.3, "pivot_height_m": 0.25})"),
              "base_radius_m");
    EXPECT_EQ(field_refused(R"({"name": "t", "base_radius_m": 0.1, "platform_radius_m": -1,
        "stroke_min_m": 0.2, "stroke_max_m": 0.3, "pivot_height_m": 0.25})"),
              "platform_radius_m");
    EXPECT_EQ(field_refused(R"({"name": "t", "base_radius_m": 0.1, "platform_radius_m": 0.12,
        "stroke_min_m": 0.3, "stroke_max_m": 0.3, "pivot_height_m": 0.25})"),
              "stroke_min_m");
    EXPECT_EQ(field_refused(kValid + R"(, "wheels": 4})"), "wheels");
    EXPECT_EQ(field_refused(kValid + R"(, "platform_joint_offset_deg": 75})"), "platform_joint_offset_deg");
    EXPECT_EQ(field_refused(kValid + R"(, "universal_joint_max_deg": 0})"), "universal_joint_max_deg");
    EXPECT_EQ(field_refused(kValid + R"(, "max_actuator_speed_m_s": -0.1})"), "max_actuator_speed_m_s");
    EXPECT_EQ(field_refused(kValid + R"(, "rom": {"dorsiflexion_deg": [30, -20]}})"), "rom.abduction_deg");
    EXPECT_EQ(field_refused(kValid + R"(, "rom": {"abduction_deg": [-10, 10], "dorsiflexion_deg": [30, -20],
        "eversion_deg": [-10, 20]}})"),
              "rom.dorsiflexion_deg");
    EXPECT_EQ(field_refused(kValid + R"(, "rom": {"twist_deg": [0, 1]}})"), "rom.twist_deg");
}

TEST(DeviceProfileJson, MissingFileIsNamed) {
    try {
        load_device_profile("/nonexistent/profile.json");
        FAIL() << "a missing file was accepted";
    } catch (const ProfileError& error) {
        EXPECT_NE(std::string(error.what()).find("/nonexistent/profile.json"), std::string::npos);
    }
}

}  // namespace
}  // namespace talus::kinematics
