#include "talus/kinematics/forward_kinematics.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "talus/kinematics/device_pose.hpp"
#include "talus/kinematics/jacobian.hpp"

namespace talus::kinematics {
namespace {

struct Evaluation {
    LegLengths error_m;
    Eigen::Matrix3d jacobian;
    double residual_m;  // max |error|
};

Evaluation evaluate(const Mechanism& mechanism, const Angles& angles, const LegLengths& target) {
    Evaluation e;
    e.error_m =
        lengths_with_orientation_jacobian(mechanism, device_pose(mechanism, angles), e.jacobian) - target;
    e.residual_m = e.error_m.cwiseAbs().maxCoeff();
    return e;
}

// A Newton step, damped (Levenberg-Marquardt) only where the Jacobian is too close to singular to invert:
// the paper's layout is singular at neutral, and a plain step there is undefined.
Angles newton_step(const Evaluation& e) {
    const double det = e.jacobian.determinant();
    const double scale = e.jacobian.cwiseAbs().maxCoeff();
    if (std::abs(det) > 1e-9 * scale * scale * scale) {
        return -(e.jacobian.inverse() * e.error_m);  // closed-form 3x3 inverse
    }
    const double damping = 1e-6 * scale * scale + 1e-12;
    const Eigen::Matrix3d normal =
        e.jacobian.transpose() * e.jacobian + damping * Eigen::Matrix3d::Identity();
    return -normal.ldlt().solve(e.jacobian.transpose() * e.error_m);
}

double one_norm_condition(const Eigen::Matrix3d& jacobian) {
    const double det = jacobian.determinant();
    if (det == 0.0 || !std::isfinite(det)) {
        return std::numeric_limits<double>::infinity();
    }
    const auto one_norm = [](const Eigen::Matrix3d& m) { return m.cwiseAbs().colwise().sum().maxCoeff(); };
    return one_norm(jacobian) * one_norm(jacobian.inverse());
}

ForwardKinematicsResult failure(ForwardKinematicsResult result, const std::string& why) {
    result.converged = false;
    result.failure = why;
    return result;
}

}  // namespace

ForwardKinematicsResult forward_kinematics(const Mechanism& mechanism, const LegLengths& lengths_m,
                                           const ForwardKinematicsOptions& options) {
    ForwardKinematicsResult result;
    if (!lengths_m.allFinite() || (lengths_m.array() <= 0.0).any()) {
        return failure(result, "leg lengths must be positive finite numbers");
    }
    Angles angles = options.initial_angles_rad;
    Evaluation current = evaluate(mechanism, angles, lengths_m);
    while (current.residual_m > options.tolerance_m) {
        if (result.iterations == options.max_iterations) {
            std::ostringstream why;
            why << "no orientation about the pivot gives these lengths (Newton stopped after "
                << options.max_iterations << " iterations " << current.residual_m << " m away)";
            result.angles_rad = angles;
            result.residual_m = current.residual_m;
            return failure(result, why.str());
        }
        ++result.iterations;
        const Angles step = newton_step(current);
        // Backtrack until the residual falls: keeps Newton from leaping onto another assembly branch.
        double fraction = 1.0;
        Evaluation trial = evaluate(mechanism, angles + step, lengths_m);
        while (trial.error_m.squaredNorm() >= current.error_m.squaredNorm() && fraction > 1e-4) {
            fraction *= 0.5;
            trial = evaluate(mechanism, angles + fraction * step, lengths_m);
        }
        if (fraction <= 1e-4) {
            result.angles_rad = angles;
            result.residual_m = current.residual_m;
            return failure(result,
                           "no orientation about the pivot gives these lengths (the residual stopped "
                           "falling: the lengths are out of reach)");
        }
        angles += fraction * step;
        current = trial;
    }
    result.angles_rad = angles;
    result.residual_m = current.residual_m;
    // The 1-norm condition number from the closed-form inverse: within a factor of 3 of the 2-norm one for a
    // 3x3 matrix, and a fraction of the cost of an SVD at the end of every solve.
    const double condition = one_norm_condition(current.jacobian);
    if (!(condition <= options.max_condition_number)) {
        std::ostringstream why;
        why << "these lengths belong to a singular pose (orientation Jacobian condition number " << condition
            << "): more than one orientation gives them, so none can be trusted";
        return failure(result, why.str());
    }
    result.converged = true;
    return result;
}

}  // namespace talus::kinematics
