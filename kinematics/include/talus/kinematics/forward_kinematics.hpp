#pragma once
// Forward kinematics of the device model: three leg lengths to the orientation about the pivot.
//
// Newton's method on the analytic orientation Jacobian, with a backtracking line search on the squared
// length residual. Converged when max_i |l_i(q) - l_i| <= tolerance_m; then the Jacobian at the answer must
// be better conditioned than max_condition_number (1-norm condition number), because near a singular pose two
// orientations give the same lengths and the answer cannot be trusted. Anything else is a failure with a
// reason, never a pose.
#include <string>

#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/pose.hpp"

namespace talus::kinematics {

struct ForwardKinematicsOptions {
    Angles initial_angles_rad = Angles::Zero();  // a good guess (the last pose) makes it faster and safer
    double tolerance_m = 1e-12;
    int max_iterations = 40;
    double max_condition_number = 1e6;
};

struct ForwardKinematicsResult {
    bool converged = false;
    Angles angles_rad = Angles::Zero();
    int iterations = 0;
    double residual_m = 0.0;  // max_i |l_i(q) - l_i| at the returned angles
    std::string failure;      // why there is no answer, when converged is false
};

ForwardKinematicsResult forward_kinematics(const Mechanism& mechanism, const LegLengths& lengths_m,
                                           const ForwardKinematicsOptions& options = {});

}  // namespace talus::kinematics
