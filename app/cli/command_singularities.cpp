// talus-cli singularities: the paper's 64 angle sets, and the margin of the clinical range.
#include <ostream>

#include <nlohmann/json.hpp>

#include "argument_list.hpp"
#include "commands.hpp"
#include "json_output.hpp"
#include "profile_option.hpp"
#include "talus/kinematics/foot_side.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/singularities.hpp"

namespace talus::cli {
namespace {

nlohmann::json angle_sets_json(const kinematics::AngleSetAnalysis& analysis) {
    nlohmann::json sets = nlohmann::json::array();
    for (const auto& set : analysis.sets) {
        sets.push_back({{"angles_deg", vector_json(set.angles_deg)},
                        {"orientation_group", set.orientation_group},
                        {"position_determinant", set.position_determinant},
                        {"orientation_determinant", set.orientation_determinant},
                        {"position_singular", set.position_singular},
                        {"orientation_singular", set.orientation_singular},
                        {"angular_velocity_determinant", set.angular_velocity_determinant},
                        {"mechanism_singular", set.mechanism_singular}});
    }
    return {{"sets", sets},
            {"distinct_orientations", analysis.orientation_groups},
            {"position",
             {{"singular_sets", analysis.position_singular_sets},
              {"singular_orientations", analysis.position_singular_groups}}},
            {"orientation",
             {{"singular_sets", analysis.orientation_singular_sets},
              {"singular_orientations", analysis.orientation_singular_groups}}},
            {"mechanism",
             {{"singular_sets", analysis.mechanism_singular_sets},
              {"singular_orientations", analysis.mechanism_singular_groups}}}};
}

nlohmann::json finite_or_null(double value) {
    return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json();
}

// A pose only where one was found: an infinite distance means none on the grid.
nlohmann::json pose_or_null(double distance_deg, const Eigen::Vector3d& pose_deg) {
    return std::isfinite(distance_deg) ? vector_json(pose_deg) : nlohmann::json();
}

nlohmann::json margin_json(const kinematics::SingularityMargin& m) {
    return {{"jacobian", "angular velocity (free of Euler-angle gimbal lock)"},
            {"condition_bound", m.condition_bound},
            {"grid_step_deg", m.grid_step_deg},
            {"worst_condition_in_range", finite_or_null(m.worst_condition_in_range)},
            {"worst_pose_deg", vector_json(m.worst_pose_deg)},
            {"distance_to_ill_conditioned_deg", finite_or_null(m.distance_to_ill_conditioned_deg)},
            {"nearest_ill_conditioned_deg",
             pose_or_null(m.distance_to_ill_conditioned_deg, m.nearest_ill_conditioned_deg)},
            {"distance_to_singular_deg", finite_or_null(m.distance_to_singular_deg)},
            {"nearest_singular_deg", pose_or_null(m.distance_to_singular_deg, m.nearest_singular_deg)},
            {"neutral_abduction_sensitivity_m_per_deg", m.neutral_abduction_sensitivity_m_per_deg}};
}

}  // namespace

int run_singularities(const std::vector<std::string>& words, CommandContext& context) {
    const ArgumentList arguments(words);
    arguments.allow_only({"profile", "condition-bound", "step"});
    const double bound = parse_number(arguments.option_or("condition-bound", "50"), "--condition-bound");
    const double step = parse_number(arguments.option_or("step", "1"), "--step");
    if (bound <= 1.0) {
        throw UsageError("--condition-bound must be above 1");
    }
    if (step <= 0.0 || step > 30.0) {
        throw UsageError("--step must be in (0, 30] degrees");
    }
    const kinematics::DeviceProfile profile = profile_from_option(arguments);
    const kinematics::Mechanism mechanism = kinematics::make_mechanism(profile);
    // The clinical range is the foot's; mirrored onto the platform it differs per foot (foot_side.hpp). The
    // foot whose range comes closer to a singular pose is reported; poses are the platform's angles.
    kinematics::SingularityMargin margin;
    kinematics::FootSide reported = kinematics::FootSide::kRight;
    for (const kinematics::FootSide side : kinematics::kBothFeet) {
        const kinematics::SingularityMargin foot = kinematics::singularity_margin(
            mechanism, kinematics::platform_range(profile.clinical_range(), side), bound, step);
        if (side == kinematics::FootSide::kRight ||
            foot.worst_condition_in_range > margin.worst_condition_in_range) {
            margin = foot;
            reported = side;
        }
    }
    nlohmann::json margin_out = margin_json(margin);
    margin_out["foot"] = std::string(kinematics::kFootSideNames.name(reported));
    const nlohmann::json out{{"profile", profile.name},
                             {"angle_sets", angle_sets_json(kinematics::singular_angle_sets(mechanism))},
                             {"clinical_range_margin", margin_out}};
    context.out << out.dump(2) << "\n";
    return kAnswered;
}

}  // namespace talus::cli
