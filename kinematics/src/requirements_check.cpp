#include "talus/kinematics/requirements_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <sstream>

#include "talus/kinematics/ankle_axis_shift.hpp"
#include "talus/kinematics/device_pose.hpp"
#include "talus/kinematics/foot_side.hpp"
#include "talus/kinematics/load_case_forces.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/pose_check.hpp"
#include "talus/kinematics/range_grid.hpp"
#include "talus/kinematics/range_of_motion_check.hpp"

namespace talus::kinematics {
namespace {

/// The six directions of motion, in the order of the paper's list.
struct Direction {
    const char* name;
    int axis;  // 0 psi, 1 theta, 2 phi
    int sign;  // +1 toward the range's maximum, -1 toward its minimum
};
constexpr std::array<Direction, 6> kDirections{{{"dorsiflexion", 1, +1},
                                                {"plantarflexion", 1, -1},
                                                {"abduction", 0, +1},
                                                {"adduction", 0, -1},
                                                {"eversion", 2, +1},
                                                {"inversion", 2, -1}}};
// The paper's requirements are the foot's, and a device serves either foot: every row is judged for both
// feet mirrored onto the platform (foot_side.hpp, kBothFeet), and the worse of the two counts.

std::string foot_name(FootSide side) {
    return std::string(kFootSideNames.name(side)) + " foot";
}

/// The same clinical direction on the platform for this foot (eversion is +phi for a right foot, -phi for a
/// left one).
Direction on_platform(const Direction& direction, FootSide side) {
    const int sign = clinical_to_platform_signs(side)[direction.axis] > 0.0 ? 1 : -1;
    return {direction.name, direction.axis, direction.sign * sign};
}

/// How far a direction's reach is sought: the largest angle a profile's range may name.
constexpr double kReachLimit_deg = 90.0;

std::string number(double value, int precision = 4) {
    std::ostringstream out;
    out.precision(precision);
    out << value;
    return out.str();
}

std::string pose_text(const Eigen::Vector3d& pose_deg) {
    return "pose (psi, theta, phi) = (" + number(pose_deg[0]) + ", " + number(pose_deg[1]) + ", " +
           number(pose_deg[2]) + ") deg";
}

/// The largest angle along one direction (the other two at zero) up to which every step from neutral is
/// reachable; 0 when neutral itself is not.
double reach_deg(const Mechanism& mechanism, const Direction& direction, double step_deg) {
    const int steps = static_cast<int>(std::ceil(kReachLimit_deg / step_deg));
    double reached = 0.0;
    for (int s = 0; s <= steps; ++s) {
        Eigen::Vector3d pose_deg = Eigen::Vector3d::Zero();
        pose_deg[direction.axis] = direction.sign * kReachLimit_deg * s / steps;
        if (!is_pose_reachable(mechanism, device_pose(mechanism, angles_from_degrees(pose_deg[0], pose_deg[1],
                                                                                     pose_deg[2])))) {
            break;
        }
        reached = pose_deg[direction.axis];
    }
    return reached;
}

double range_end(const RangeOfMotion& range, const Direction& direction) {
    const AngleRange& span = range.axis(direction.axis);
    return direction.sign > 0 ? span.max_deg : span.min_deg;
}

RequirementRow direction_row(const Mechanism& mechanism, const RangeOfMotion& range,
                             const Direction& direction, double step_deg) {
    const double bound = range_end(range, direction);
    // The clinical angle each foot reaches (the platform's reach mirrored back); the lesser one counts.
    double reached = 0.0;
    std::string per_foot;
    for (std::size_t f = 0; f < kBothFeet.size(); ++f) {
        const Direction platform = on_platform(direction, kBothFeet[f]);
        const double foot_reach = reach_deg(mechanism, platform, step_deg) * platform.sign * direction.sign;
        if (f == 0 || std::abs(foot_reach) < std::abs(reached)) {
            reached = foot_reach;
        }
        per_foot += (f == 0 ? "" : ", ") + foot_name(kBothFeet[f]) + " " + number(foot_reach);
    }
    RequirementRow row;
    row.name = std::string("range_") + direction.name;
    row.requirement = std::string(direction.name) + " to " + number(bound) + " deg";
    row.unit = "deg";
    row.measured = reached;
    row.bound = bound;
    row.met = direction.sign > 0 ? reached >= bound : reached <= bound;
    row.how = std::string(direction.name) + " alone (the other angles zero), walked from neutral every " +
              number(step_deg) + " deg up to " + number(kReachLimit_deg) +
              " deg: the furthest angle up to which every step is reachable (stroke and joint limits, as "
              "check_pose), for each foot mirrored onto the platform, the lesser (" +
              per_foot + " deg)";
    return row;
}

RequirementRow combined_range_row(const Mechanism& mechanism, const RangeOfMotion& range, double step_deg) {
    std::int64_t unreachable = 0;
    std::int64_t checked = 0;
    std::string first_unreachable;
    std::string tightest;
    double least_spare_m = 0.0;
    for (std::size_t f = 0; f < kBothFeet.size(); ++f) {
        const RangeOfMotionReport report =
            check_range_of_motion(mechanism, platform_range(range, kBothFeet[f]), step_deg);
        unreachable += report.poses_unreachable;
        checked += report.poses_checked;
        if (report.first_unreachable_deg && first_unreachable.empty()) {
            first_unreachable =
                foot_name(kBothFeet[f]) + ", platform " + pose_text(*report.first_unreachable_deg);
            if (!report.first_unreachable_violations.empty()) {
                first_unreachable += " (" + describe(report.first_unreachable_violations.front()) + ")";
            }
        }
        if (f == 0 || report.min_stroke_spare_m < least_spare_m) {
            least_spare_m = report.min_stroke_spare_m;
            tightest = foot_name(kBothFeet[f]) + ", platform " + pose_text(report.tightest_pose_deg);
        }
    }
    RequirementRow row;
    row.name = "range_all_combinations";
    row.requirement = "every combination of the clinical range reachable, for either foot";
    row.unit = "poses unreachable";
    row.measured = static_cast<double>(unreachable);
    row.bound = 0.0;
    row.met = unreachable == 0;
    row.how = "check_range_of_motion: every (psi, theta, phi) of the range on a " + number(step_deg) +
              " deg grid, corners included, mirrored onto the platform for each foot (" +
              std::to_string(checked) + " poses)";
    row.where = !first_unreachable.empty() ? "first unreachable: " + first_unreachable
                                           : "tightest: " + tightest + ", " + number(least_spare_m * 1000.0) +
                                                 " mm of stroke to spare";
    return row;
}

/// Whether `a` is the worse case: a singular pose before any force, then the larger leg force.
bool worse_than(const WorstLegForce& a, const WorstLegForce& b) {
    if (a.all_solved() != b.all_solved()) {
        return !a.all_solved();
    }
    return a.max_abs_leg_force_n > b.max_abs_leg_force_n;
}

/// A force row: worst |f_i| against the rating; singular poses fail it whatever the rating.
void judge_force(RequirementRow& row, const WorstLegForce& worst, const std::optional<double>& rating_n,
                 const std::string& worst_detail = "") {
    row.unit = "N";
    row.bound = rating_n;
    if (worst.poses_checked > worst.singular_poses) {
        row.measured = worst.max_abs_leg_force_n;
    }
    if (!worst.all_solved()) {
        row.met = false;
    } else if (rating_n && row.measured) {
        row.met = *row.measured <= *rating_n;
    }
    std::ostringstream where;
    if (worst.leg >= 0) {
        where << "leg " << worst.leg + 1 << " " << (worst.leg_force_n >= 0.0 ? "pushes " : "pulls ")
              << number(std::abs(worst.leg_force_n)) << " N at " << pose_text(worst.pose_deg) << worst_detail;
    }
    if (!worst.all_solved()) {
        where << (worst.leg >= 0 ? "; " : "") << worst.singular_poses << " of " << worst.poses_checked
              << " poses singular (no finite leg forces), the first at "
              << pose_text(*worst.first_singular_deg);
    }
    row.where = where.str();
}

RequirementRow support_row(const Mechanism& mechanism, const DeviceProfile& profile, const LoadCases& cases,
                           double step_deg) {
    const RangeOfMotion range = profile.clinical_range();
    WorstLegForce worst;
    for (std::size_t f = 0; f < kBothFeet.size(); ++f) {
        const WorstLegForce foot =
            worst_support_leg_force(mechanism, platform_range(range, kBothFeet[f]), cases, step_deg);
        if (f == 0 || worse_than(foot, worst)) {
            worst = foot;
        }
    }
    RequirementRow row;
    row.name = "support";
    row.requirement = "support " + number(cases.support_load_n) +
                      " N anywhere on the foot plate at every pose of the range (worst leg force within the "
                      "actuators' rating)";
    const std::string load_point = ", load at (" + number(worst.load_point_m[0]) + ", " +
                                   number(worst.load_point_m[1]) + ", " + number(worst.load_point_m[2]) +
                                   ") m";
    judge_force(row, worst, profile.max_actuator_force_n, load_point);
    const FootPlate& plate = cases.foot_plate;
    row.how =
        "statics (J_w^T f = -moment about the pivot) at every pose of the range on a " + number(step_deg) +
        " deg grid, the load at each corner of the plate x " + number(plate.x_min_m) + ".." +
        number(plate.x_max_m) + " m, y " + number(plate.y_min_m) + ".." + number(plate.y_max_m) + " m, " +
        number(plate.surface_height_m) +
        " m above the pivot, pointing down (the corners bound the whole plate: the forces are affine in "
        "the load point), plus the platform's weight " +
        number(cases.platform_weight_n) + " N";
    return row;
}

RequirementRow mobilisation_row(const Mechanism& mechanism, const DeviceProfile& profile,
                                const LoadCases& cases, const Direction& direction, double step_deg) {
    const RangeOfMotion range = profile.clinical_range();
    WorstLegForce worst;
    for (std::size_t f = 0; f < kBothFeet.size(); ++f) {
        const Direction platform = on_platform(direction, kBothFeet[f]);
        const WorstLegForce foot = worst_mobilisation_leg_force(
            mechanism, platform_range(range, kBothFeet[f]), cases, platform.axis, platform.sign, step_deg);
        if (f == 0 || worse_than(foot, worst)) {
            worst = foot;
        }
    }
    const auto axis = static_cast<std::size_t>(direction.axis);
    const double end_deg = range_end(range, direction);
    const double paper_torque = cases.mobilisation_force_n * cases.mobilisation_lever_arm_m[axis];
    const double passive_torque = cases.passive_stiffness_n_m_per_rad[axis] * std::abs(radians(end_deg));
    RequirementRow row;
    row.name = std::string("mobilisation_") + direction.name;
    row.requirement = "produce " + number(cases.mobilisation_force_n) + " N at " +
                      number(cases.mobilisation_lever_arm_m[axis]) + " m (" + number(paper_torque) +
                      " N m) to mobilise in " + direction.name +
                      ", or the ankle's passive resistance if larger";
    judge_force(row, worst, profile.max_actuator_force_n);
    row.how = std::string(direction.name) + " alone from neutral to " + number(end_deg) + " deg every " +
              number(step_deg) + " deg: a couple against the motion of max(" + number(paper_torque) +
              " N m, " + number(cases.passive_stiffness_n_m_per_rad[axis]) + " N m/rad x angle) (" +
              number(passive_torque) + " N m at the end), with the platform's " +
              number(cases.platform_weight_n) + " N and the foot's " + number(cases.foot_weight_n) +
              " N at their centres of mass";
    return row;
}

RequirementRow mass_row(const DeviceProfile& profile) {
    RequirementRow row;
    row.name = "mass";
    row.requirement = "weigh at most " + number(kPaperMaxMass_kg) + " kg";
    row.unit = "kg";
    row.bound = kPaperMaxMass_kg;
    if (!profile.component_masses_kg) {
        row.how = "unknown: the profile gives no component_masses_kg, and a mass is never estimated";
        return row;
    }
    const auto& masses = *profile.component_masses_kg;
    const double total = std::accumulate(masses.begin(), masses.end(), 0.0,
                                         [](double sum, const auto& entry) { return sum + entry.second; });
    row.measured = total;
    row.met = total <= kPaperMaxMass_kg;
    row.how =
        "the sum of the profile's component_masses_kg (" + std::to_string(masses.size()) + " components)";
    return row;
}

/// Not one of the paper's: the platform turns about a pivot below the foot, the ankle about its own axis
/// above the plate, and the strapped foot is carried off the ankle's axis by the difference
/// (ankle_axis_shift.hpp). Judged against the profile's clinical bound over the whole range.
RequirementRow ankle_shift_row(const Mechanism& mechanism, const DeviceProfile& profile, double step_deg) {
    const RangeOfMotion range = profile.clinical_range();
    double worst_m = 0.0;
    Eigen::Vector3d worst_pose_deg = Eigen::Vector3d::Zero();
    std::string worst_foot;
    std::int64_t checked = 0;
    for (const FootSide side : kBothFeet) {
        for_each_pose_in(platform_range(range, side), step_deg, [&](const Eigen::Vector3d& pose_deg) {
            ++checked;
            const double shift_m =
                ankle_axis_shift(mechanism, angles_from_degrees(pose_deg[0], pose_deg[1], pose_deg[2]),
                                 mechanism.ankle_axis_height_m)
                    .shift_norm_m();
            if (shift_m > worst_m) {
                worst_m = shift_m;
                worst_pose_deg = pose_deg;
                worst_foot = foot_name(side);
            }
        });
    }
    const double radius_m = mechanism.load_cases.foot_plate.surface_height_m + mechanism.ankle_axis_height_m;
    RequirementRow row;
    row.name = "ankle_shift";
    row.requirement =
        "keep the ankle's axis within the profile's ankle_shift_max_m of its neutral place over "
        "the range (not the paper's: the pivot is below the foot, the ankle above the plate)";
    row.unit = "cm";
    row.measured = worst_m * 100.0;
    if (mechanism.ankle_shift_max_m) {
        row.bound = *mechanism.ankle_shift_max_m * 100.0;
        row.met = worst_m <= *mechanism.ankle_shift_max_m;
    }
    row.how = "|(R - I) a_P| with a_P " + number(radius_m * 100.0) + " cm above the pivot (the plate's top " +
              number(mechanism.load_cases.foot_plate.surface_height_m * 100.0) + " cm + the ankle axis " +
              number(mechanism.ankle_axis_height_m * 100.0) +
              " cm, the profile's ankle_axis_height_m or its default; a patient may have their own) at every "
              "pose of the range on a " +
              number(step_deg) + " deg grid, for each foot (" + std::to_string(checked) + " poses)" +
              (mechanism.ankle_shift_max_m ? "" : "; unknown: the profile gives no ankle_shift_max_m");
    row.where = worst_foot + ", " + pose_text(worst_pose_deg);
    return row;
}

}  // namespace

bool RequirementsReport::all_met() const {
    return std::all_of(rows.begin(), rows.end(),
                       [](const RequirementRow& row) { return row.met.value_or(false); });
}

RequirementsReport check_requirements(const DeviceProfile& profile, const RequirementsOptions& options) {
    RequirementsReport report;
    report.options = options;
    report.default_load_cases = !profile.load_cases;
    const LoadCases cases = profile.effective_load_cases();
    const Mechanism mechanism = make_mechanism(profile);
    const RangeOfMotion range = profile.clinical_range();
    for (const Direction& direction : kDirections) {
        report.rows.push_back(direction_row(mechanism, range, direction, options.direction_step_deg));
    }
    report.rows.push_back(combined_range_row(mechanism, range, options.range_grid_step_deg));
    report.rows.push_back(mass_row(profile));
    report.rows.push_back(support_row(mechanism, profile, cases, options.range_grid_step_deg));
    for (const Direction& direction : kDirections) {
        report.rows.push_back(
            mobilisation_row(mechanism, profile, cases, direction, options.direction_step_deg));
    }
    report.rows.push_back(ankle_shift_row(mechanism, profile, options.range_grid_step_deg));
    return report;
}

}  // namespace talus::kinematics
