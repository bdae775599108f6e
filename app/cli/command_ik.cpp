// talus-cli ik: leg lengths for a pose, by the geometric method (eq. 4) or screw theory (eq. 5-6).
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "argument_list.hpp"
#include "commands.hpp"
#include "json_output.hpp"
#include "profile_option.hpp"
#include "talus/kinematics/inverse_kinematics_geometric.hpp"
#include "talus/kinematics/inverse_kinematics_screw.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/pose_check.hpp"

namespace talus::cli {
namespace {

using kinematics::Pose;

kinematics::LegLengths lengths_by(const std::string& method, const kinematics::Mechanism& mechanism,
                                  const Pose& pose) {
    return method == "screw" ? kinematics::inverse_kinematics_screw(mechanism, pose)
                             : kinematics::inverse_kinematics_geometric(mechanism, pose);
}

Pose pose_from(const std::vector<double>& v) {
    return Pose::from_degrees(v[0], v[1], v[2], v[3], v[4], v[5]);
}

int answer_one_pose(const ArgumentList& arguments, const kinematics::Mechanism& mechanism,
                    const std::string& method, CommandContext& context) {
    const Pose pose =
        pose_from(parse_number_list(*arguments.option("pose"), 6, "--pose x,y,z,psi,theta,phi"));
    const kinematics::PoseCheck check = kinematics::check_pose(mechanism, pose);
    const kinematics::LegLengths lengths = lengths_by(method, mechanism, pose);
    nlohmann::json violations = nlohmann::json::array();
    for (const auto& violation : check.violations) {
        violations.push_back(to_json(violation));
    }
    const nlohmann::json out{{"method", method},
                             {"pose",
                              {{"x_m", pose.position_m.x()},
                               {"y_m", pose.position_m.y()},
                               {"z_m", pose.position_m.z()},
                               {"psi_deg", pose.angles_deg()[0]},
                               {"theta_deg", pose.angles_deg()[1]},
                               {"phi_deg", pose.angles_deg()[2]}}},
                             {"lengths_m", vector_json(lengths)},
                             {"valid", check.valid()},
                             {"violations", violations}};
    context.out << out.dump(2) << "\n";
    return check.valid() ? kAnswered : kAnswerIsNo;
}

// Rows "x,y,z,psi,theta,phi" in; rows "l1,l2,l3,valid" out. A malformed row is bad input and stops the run
// before anything is printed, so the output never silently drops or shifts a row.
int answer_csv(const std::string& file, const kinematics::Mechanism& mechanism, const std::string& method,
               CommandContext& context) {
    std::ifstream stream(file);
    if (!stream) {
        throw UsageError("--csv: cannot read '" + file + "'");
    }
    std::ostringstream out;
    out << std::setprecision(12);
    std::string line;
    int line_number = 0;
    while (std::getline(stream, line)) {
        ++line_number;
        if (!line.empty() && line.back() == '\r') {
            line.pop_back();
        }
        if (line.empty() || line[0] == '#' || (line_number == 1 && line.rfind("x,", 0) == 0)) {
            continue;  // blank lines, comments and a header row
        }
        const Pose pose =
            pose_from(parse_number_list(line, 6, file + " line " + std::to_string(line_number)));
        const kinematics::LegLengths lengths = lengths_by(method, mechanism, pose);
        out << lengths[0] << "," << lengths[1] << "," << lengths[2] << ","
            << (kinematics::check_pose(mechanism, pose).valid() ? "true" : "false") << "\n";
    }
    context.out << "l1,l2,l3,valid\n" << out.str();
    return kAnswered;
}

}  // namespace

int run_ik(const std::vector<std::string>& words, CommandContext& context) {
    const ArgumentList arguments(words);
    arguments.allow_only({"pose", "csv", "method", "profile"});
    const std::string method = arguments.option_or("method", "geometric");
    if (method != "geometric" && method != "screw") {
        throw UsageError("--method must be geometric or screw, not '" + method + "'");
    }
    if (arguments.option("pose").has_value() == arguments.option("csv").has_value()) {
        throw UsageError("give exactly one of --pose x,y,z,psi,theta,phi or --csv FILE");
    }
    const kinematics::Mechanism mechanism = kinematics::make_mechanism(profile_from_option(arguments));
    if (const auto file = arguments.option("csv")) {
        return answer_csv(*file, mechanism, method, context);
    }
    return answer_one_pose(arguments, mechanism, method, context);
}

}  // namespace talus::cli
