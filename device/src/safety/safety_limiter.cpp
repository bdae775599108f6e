#include "talus/device/safety/safety_limiter.hpp"

#include <cmath>
#include <cstdio>

#include "talus/kinematics/device_pose.hpp"
#include "talus/kinematics/forward_kinematics.hpp"
#include "talus/kinematics/pose_check.hpp"
#include "talus/kinematics/session_leg_force.hpp"
#include "text_format.hpp"

namespace talus::device {

using detail::format;

SafetyLimiter::SafetyLimiter(SafetyLimits limits, std::optional<kinematics::Mechanism> mechanism)
    : limits_(limits), mechanism_(std::move(mechanism)) {}

void SafetyLimiter::note_measured(const kinematics::LegLengths& lengths_m) {
    measured_m_ = lengths_m;
}

std::optional<std::string> SafetyLimiter::check(const Setpoint& setpoint) {
    if (!setpoint.lengths_m.allFinite() || !std::isfinite(setpoint.time_s)) {
        return "setpoint " + std::to_string(setpoint.sequence) + " has a length or time that is not a number";
    }
    if (auto violation = check_stroke(setpoint)) {
        return violation;
    }
    if (auto violation = check_speed(setpoint)) {
        return violation;
    }
    if (auto violation = check_workspace(setpoint)) {
        return violation;
    }
    previous_ = setpoint;
    return std::nullopt;
}

std::optional<std::string> SafetyLimiter::preview(const Setpoint& setpoint) const {
    SafetyLimiter scratch = *this;  // the very same checks, on a copy of what they remember
    return scratch.check(setpoint);
}

std::optional<std::string> SafetyLimiter::check_stroke(const Setpoint& setpoint) const {
    for (int leg = 0; leg < 3; ++leg) {
        const double length_m = setpoint.lengths_m[leg];
        if (length_m < limits_.stroke_min_m || length_m > limits_.stroke_max_m) {
            return format("setpoint at t=%.3f s: leg %d length %.6f m outside the stroke %.6f..%.6f m",
                          setpoint.time_s, leg + 1, length_m, limits_.stroke_min_m, limits_.stroke_max_m);
        }
    }
    return std::nullopt;
}

std::optional<std::string> SafetyLimiter::check_speed(const Setpoint& setpoint) const {
    const double allowed_m_s = limits_.max_speed_m_s * kSpeedAllowance;
    if (!previous_) {
        if (!measured_m_) {
            return std::string(
                "no measured lengths yet: the first setpoint cannot be checked against where the "
                "legs are");
        }
        const double step_m = (setpoint.lengths_m - *measured_m_).cwiseAbs().maxCoeff();
        const double allowed_step_m = allowed_m_s * kFirstStepWindow_s;
        if (step_m > allowed_step_m) {
            return format(
                "first setpoint at t=%.3f s is %.6f m from the measured lengths (at most %.6f m): "
                "motion must start where the legs are",
                setpoint.time_s, step_m, allowed_step_m);
        }
        return std::nullopt;
    }
    const double dt_s = setpoint.time_s - previous_->time_s;
    if (!(dt_s > 0.0)) {
        return format("setpoint at t=%.6f s does not come after the previous one at t=%.6f s",
                      setpoint.time_s, previous_->time_s);
    }
    for (int leg = 0; leg < 3; ++leg) {
        const double speed_m_s = std::abs(setpoint.lengths_m[leg] - previous_->lengths_m[leg]) / dt_s;
        if (speed_m_s > allowed_m_s) {
            return format("setpoint at t=%.3f s: leg %d would move at %.4f m/s, above the limit %.4f m/s",
                          setpoint.time_s, leg + 1, speed_m_s, limits_.max_speed_m_s);
        }
    }
    return std::nullopt;
}

std::optional<std::string> SafetyLimiter::check_workspace(const Setpoint& setpoint) {
    if (!mechanism_) {
        return std::nullopt;
    }
    kinematics::ForwardKinematicsOptions options;
    options.initial_angles_rad = last_angles_rad_;
    options.tolerance_m = sessions::kSetpointPoseTolerance_m;
    const kinematics::ForwardKinematicsResult pose =
        kinematics::forward_kinematics(*mechanism_, setpoint.lengths_m, options);
    if (!pose.converged) {
        return format("setpoint at t=%.3f s: no platform pose has these leg lengths (%s)", setpoint.time_s,
                      pose.failure.c_str());
    }
    const kinematics::PoseCheck check =
        kinematics::check_pose(*mechanism_, kinematics::device_pose(*mechanism_, pose.angles_rad));
    if (!check.valid()) {
        return format("setpoint at t=%.3f s: %s", setpoint.time_s,
                      kinematics::describe(check.violations.front()).c_str());
    }
    if (auto violation = check_force(setpoint, pose.angles_rad)) {
        return violation;
    }
    last_angles_rad_ = pose.angles_rad;
    return std::nullopt;
}

std::optional<std::string> SafetyLimiter::check_force(const Setpoint& setpoint,
                                                      const kinematics::Angles& angles_rad) const {
    if (!mechanism_->max_actuator_force_n) {
        return std::nullopt;
    }
    const double rating_n = *mechanism_->max_actuator_force_n;
    const std::optional<kinematics::SessionLegForce> force =
        kinematics::session_leg_force(*mechanism_, angles_rad);
    if (!force) {
        return format("setpoint at t=%.3f s: the pose is singular, no finite actuator forces hold it",
                      setpoint.time_s);
    }
    if (!(force->max_abs_leg_force_n <= rating_n)) {
        return format(
            "setpoint at t=%.3f s: leg %d would carry %.1f N under the session's loads, above the "
            "actuators' rating %.1f N",
            setpoint.time_s, force->leg + 1, force->max_abs_leg_force_n, rating_n);
    }
    return std::nullopt;
}

}  // namespace talus::device
