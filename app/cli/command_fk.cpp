// talus-cli fk: the device's orientation about its pivot from three leg lengths.
#include <ostream>

#include <nlohmann/json.hpp>

#include "argument_list.hpp"
#include "commands.hpp"
#include "json_output.hpp"
#include "profile_option.hpp"
#include "talus/kinematics/forward_kinematics.hpp"
#include "talus/kinematics/mechanism.hpp"

namespace talus::cli {

int run_fk(const std::vector<std::string>& words, CommandContext& context) {
    const ArgumentList arguments(words);
    arguments.allow_only({"lengths", "profile", "guess"});
    const auto lengths_text = arguments.option("lengths");
    if (!lengths_text) {
        throw UsageError("--lengths l1,l2,l3 is required");
    }
    const std::vector<double> l = parse_number_list(*lengths_text, 3, "--lengths l1,l2,l3");
    for (double length : l) {
        if (length <= 0.0) {
            throw UsageError("--lengths: every length must be positive (metres)");
        }
    }
    kinematics::ForwardKinematicsOptions options;
    if (const auto guess = arguments.option("guess")) {
        const std::vector<double> g = parse_number_list(*guess, 3, "--guess psi,theta,phi");
        options.initial_angles_rad = kinematics::angles_from_degrees(g[0], g[1], g[2]);
    }
    const kinematics::Mechanism mechanism = kinematics::make_mechanism(profile_from_option(arguments));
    const kinematics::ForwardKinematicsResult result =
        kinematics::forward_kinematics(mechanism, kinematics::LegLengths(l[0], l[1], l[2]), options);
    nlohmann::json out{{"converged", result.converged},
                       {"iterations", result.iterations},
                       {"residual_m", result.residual_m}};
    if (!result.converged) {
        out["error"] = result.failure;
        context.out << out.dump(2) << "\n";
        context.err << "talus-cli fk: " << result.failure << "\n";
        return kAnswerIsNo;
    }
    const Eigen::Vector3d deg = result.angles_rad * (180.0 / std::numbers::pi);
    out["pose"] = {{"psi_deg", deg[0]}, {"theta_deg", deg[1]}, {"phi_deg", deg[2]}};
    context.out << out.dump(2) << "\n";
    return kAnswered;
}

}  // namespace talus::cli
