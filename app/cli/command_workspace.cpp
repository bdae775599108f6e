// talus-cli workspace: the paper's positional or orientational sweep, with what a violin plot needs.
#include <fstream>
#include <ostream>

#include <nlohmann/json.hpp>

#include "argument_list.hpp"
#include "commands.hpp"
#include "json_output.hpp"
#include "profile_option.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/workspace.hpp"

namespace talus::cli {
namespace {

void write_points_csv(const std::string& file, const kinematics::WorkspaceResult& result) {
    std::ofstream stream(file);
    if (!stream) {
        throw UsageError("--csv: cannot write '" + file + "'");
    }
    stream << (result.kind == kinematics::WorkspaceKind::kOrientation ? "psi_deg,theta_deg,phi_deg\n"
                                                                      : "x_m,y_m,z_m\n");
    stream.precision(10);
    for (const Eigen::Vector3d& point : result.points) {
        stream << point[0] << "," << point[1] << "," << point[2] << "\n";
    }
    if (!stream) {
        throw UsageError("--csv: writing '" + file + "' failed");
    }
}

}  // namespace

int run_workspace(const std::vector<std::string>& words, CommandContext& context) {
    const ArgumentList arguments(words);
    arguments.allow_only({"kind", "samples", "csv", "profile", "threads"});
    const std::string kind = arguments.option_or("kind", "orientation");
    if (kind != "orientation" && kind != "position") {
        throw UsageError("--kind must be orientation or position, not '" + kind + "'");
    }
    kinematics::WorkspaceOptions options;
    options.kind =
        kind == "position" ? kinematics::WorkspaceKind::kPosition : kinematics::WorkspaceKind::kOrientation;
    options.samples =
        static_cast<int>(parse_integer(arguments.option_or("samples", "150"), "--samples", 2, 1000));
    options.threads =
        static_cast<int>(parse_integer(arguments.option_or("threads", "0"), "--threads", 0, 256));
    const auto csv = arguments.option("csv");
    options.keep_points = csv.has_value();
    const kinematics::Mechanism mechanism = kinematics::make_mechanism(profile_from_option(arguments));
    const kinematics::WorkspaceResult result = kinematics::sweep_workspace(mechanism, options);
    if (csv) {
        write_points_csv(*csv, result);
    }
    const std::array<const char*, 3> names =
        kind == "position" ? std::array{"x", "y", "z"} : std::array{"psi", "theta", "phi"};
    nlohmann::json axes;
    for (int axis = 0; axis < 3; ++axis) {
        axes[names[axis]] = to_json(result.axes[axis]);
    }
    const nlohmann::json out{{"kind", kind},
                             {"samples", result.samples},
                             {"units", kind == "position" ? "m" : "deg"},
                             {"evaluated", result.evaluated},
                             {"reachable", result.reachable},
                             {"axes", axes}};
    context.out << out.dump(2) << "\n";
    return kAnswered;
}

}  // namespace talus::cli
