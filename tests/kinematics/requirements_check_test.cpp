// The paper's requirements, one row each (kinematics/requirements_check.hpp), on the shipped profiles and
// on profiles changed one field at a time.
#include "talus/kinematics/requirements_check.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "random_mechanisms.hpp"
#include "talus/kinematics/ankle_axis_shift.hpp"
#include "talus/kinematics/mechanism.hpp"

namespace talus::kinematics {
namespace {

const RequirementRow& row(const RequirementsReport& report, const std::string& name) {
    const auto found = std::find_if(report.rows.begin(), report.rows.end(),
                                    [&](const RequirementRow& r) { return r.name == name; });
    if (found == report.rows.end()) {
        throw std::runtime_error("no row " + name);
    }
    return *found;
}

/// A coarse grid: these tests are about the rows, not the grid (the CLI test runs the 1 degree one).
RequirementsOptions coarse() {
    RequirementsOptions options;
    options.range_grid_step_deg = 5.0;
    options.direction_step_deg = 0.5;
    return options;
}

TEST(RequirementsCheck, EveryRequirementOfThePaperHasItsRows) {
    const RequirementsReport report = check_requirements(testing::shipped_profile("default"), coarse());
    std::vector<std::string> names;
    for (const auto& r : report.rows) {
        names.push_back(r.name);
        EXPECT_FALSE(r.how.empty()) << r.name;
        EXPECT_FALSE(r.requirement.empty()) << r.name;
    }
    EXPECT_EQ(names, (std::vector<std::string>{
                         "range_dorsiflexion", "range_plantarflexion", "range_abduction", "range_adduction",
                         "range_eversion", "range_inversion", "range_all_combinations", "mass", "support",
                         "mobilisation_dorsiflexion", "mobilisation_plantarflexion", "mobilisation_abduction",
                         "mobilisation_adduction", "mobilisation_eversion", "mobilisation_inversion",
                         "ankle_shift"}));
    EXPECT_FALSE(report.default_load_cases);
}

TEST(RequirementsCheck, TheDefaultDeviceCoversItsRangeAndItsMassIsUnknown) {
    const RequirementsReport report = check_requirements(testing::shipped_profile("default"), coarse());
    for (const char* name :
         {"range_dorsiflexion", "range_plantarflexion", "range_abduction", "range_adduction",
          "range_eversion", "range_inversion", "range_all_combinations"}) {
        EXPECT_EQ(row(report, name).met, true) << name;
    }
    EXPECT_GE(*row(report, "range_dorsiflexion").measured, 30.0);
    EXPECT_LE(*row(report, "range_plantarflexion").measured, -20.0);
    const RequirementRow& mass = row(report, "mass");
    EXPECT_FALSE(mass.measured.has_value());
    EXPECT_FALSE(mass.met.has_value());
    EXPECT_EQ(mass.bound, 2.5);
    // Unknown is not met: the report as a whole cannot say yes.
    EXPECT_FALSE(report.all_met());
    EXPECT_EQ(row(report, "support").bound, 300.0);
    EXPECT_EQ(row(report, "support").unit, "N");
}

TEST(RequirementsCheck, ThePapersGeometryFallsShortOfDorsiflexionAndEversion) {
    const RequirementsReport report = check_requirements(testing::shipped_profile("paper"), coarse());
    const RequirementRow& dorsi = row(report, "range_dorsiflexion");
    EXPECT_EQ(dorsi.met, false);
    // Dorsiflexion alone stops near 14.4 degrees, where leg 1 reaches its shortest (0.165 m); the paper's
    // 24.77 degrees (Fig. 6) is reached only with abduction or eversion as well.
    EXPECT_GE(*dorsi.measured, 14.0);
    EXPECT_LT(*dorsi.measured, 14.5);
    EXPECT_EQ(row(report, "range_eversion").met, false);
    EXPECT_EQ(row(report, "range_all_combinations").met, false);
    // No force rating: the force rows have no bound, but a singular pose inside the range fails support
    // whatever the rating.
    EXPECT_FALSE(row(report, "support").bound.has_value());
    EXPECT_EQ(row(report, "support").met, false);
    EXPECT_NE(row(report, "support").where.find("singular"), std::string::npos);
}

TEST(RequirementsCheck, ForceRowsAreJudgedAgainstTheRating) {
    DeviceProfile profile = testing::shipped_profile("default");
    profile.max_actuator_force_n = 1e5;
    const RequirementsReport strong = check_requirements(profile, coarse());
    EXPECT_EQ(row(strong, "support").met, true);
    EXPECT_EQ(row(strong, "mobilisation_dorsiflexion").met, true);
    profile.max_actuator_force_n = 1.0;
    const RequirementsReport weak = check_requirements(profile, coarse());
    EXPECT_EQ(row(weak, "support").met, false);
    EXPECT_GT(*row(weak, "support").measured, 1.0);
    profile.max_actuator_force_n.reset();
    const RequirementsReport unrated = check_requirements(profile, coarse());
    EXPECT_FALSE(row(unrated, "support").met.has_value());
    EXPECT_TRUE(row(unrated, "support").measured.has_value());
}

TEST(RequirementsCheck, ALargerSupportLoadNeedsProportionallyLargerForces) {
    DeviceProfile profile = testing::shipped_profile("default");
    LoadCases cases = *profile.load_cases;
    cases.platform_weight_n = 0.0;
    profile.load_cases = cases;
    const double at_250 = *row(check_requirements(profile, coarse()), "support").measured;
    cases.support_load_n = 500.0;
    profile.load_cases = cases;
    EXPECT_NEAR(*row(check_requirements(profile, coarse()), "support").measured, 2 * at_250, 1e-9 * at_250);
}

TEST(RequirementsCheck, MassIsJudgedOnlyFromComponentMasses) {
    DeviceProfile profile = testing::shipped_profile("default");
    profile.component_masses_kg =
        std::map<std::string, double>{{"base", 0.9}, {"platform", 0.6}, {"actuators", 1.2}};
    const RequirementRow heavy = row(check_requirements(profile, coarse()), "mass");
    EXPECT_NEAR(*heavy.measured, 2.7, 1e-12);
    EXPECT_EQ(heavy.met, false);
    profile.component_masses_kg = std::map<std::string, double>{{"everything", 2.4}};
    EXPECT_EQ(row(check_requirements(profile, coarse()), "mass").met, true);
}

TEST(RequirementsCheck, AProfileWithoutLoadCasesSaysItUsedTheDefaults) {
    DeviceProfile profile = testing::shipped_profile("default");
    const RequirementsReport own = check_requirements(profile, coarse());
    profile.load_cases.reset();
    const RequirementsReport defaults = check_requirements(profile, coarse());
    EXPECT_TRUE(defaults.default_load_cases);
    // The shipped file holds the defaults, so the numbers agree.
    EXPECT_EQ(row(defaults, "support").measured, row(own, "support").measured);
}

TEST(RequirementsCheck, TheAnklesShiftIsTheChordAtTheRangesMostTiltedCorner) {
    DeviceProfile profile = testing::shipped_profile("default");
    const RequirementsReport report = check_requirements(profile, coarse());
    const RequirementRow& shift = row(report, "ankle_shift");
    EXPECT_EQ(shift.unit, "cm");
    // 8.5 cm above the pivot; the tilt is acos(cos theta cos phi), whatever psi: the corner theta 30, phi 20
    // tilts the plate most.
    const Mechanism mechanism = make_mechanism(profile);
    double corner_cm = 0.0;
    for (const double psi : {-10.0, 10.0}) {
        for (const double phi : {-10.0, 20.0}) {
            corner_cm = std::max(
                corner_cm,
                100.0 * ankle_axis_shift(mechanism, angles_from_degrees(psi, 30, phi), 0.08).shift_norm_m());
        }
    }
    ASSERT_TRUE(shift.measured.has_value());
    EXPECT_NEAR(*shift.measured, corner_cm, 1e-9);
    EXPECT_GT(*shift.measured, 4.4);  // more than dorsiflexion alone
    EXPECT_EQ(shift.bound, 6.0);
    EXPECT_EQ(shift.met, true);
    // A tighter bound fails it; none leaves it unknown (and not met).
    profile.ankle_shift_max_m = 0.03;
    EXPECT_EQ(row(check_requirements(profile, coarse()), "ankle_shift").met, false);
    profile.ankle_shift_max_m.reset();
    const RequirementRow unknown = row(check_requirements(profile, coarse()), "ankle_shift");
    EXPECT_FALSE(unknown.met.has_value());
    EXPECT_NE(unknown.how.find("unknown"), std::string::npos) << unknown.how;
}

}  // namespace
}  // namespace talus::kinematics
