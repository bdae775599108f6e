#include "talus/device/sim/simulated_actuators.hpp"

#include <algorithm>
#include <cmath>

namespace talus::device {

SimulatedActuators::SimulatedActuators(ActuatorModel model, const kinematics::LegLengths& initial_m)
    : model_(model), positions_m_(initial_m), targets_m_(initial_m), random_(model.seed) {}

void SimulatedActuators::set_targets(const kinematics::LegLengths& targets_m) {
    // The mechanical end stops: an actuator cannot be driven past them whatever it is told.
    targets_m_ = targets_m.cwiseMax(model_.stroke_min_m).cwiseMin(model_.stroke_max_m);
}

void SimulatedActuators::halt() {
    targets_m_ = positions_m_;
}

void SimulatedActuators::advance(double dt_s) {
    constexpr double kMaxStep_s = 0.001;
    while (dt_s > 0.0) {
        const double step_s = std::min(dt_s, kMaxStep_s);
        step(step_s);
        dt_s -= step_s;
    }
}

void SimulatedActuators::step(double dt_s) {
    const double max_move_m = model_.max_speed_m_s * speed_fraction_ * dt_s;
    // The exact response of a first-order lag over dt to a constant target, then the speed limit.
    // No time constant: an ideal drive, at its target within the step (speed permitting).
    const double lag_fraction =
        model_.lag_time_constant_s > 0.0 ? 1.0 - std::exp(-dt_s / model_.lag_time_constant_s) : 1.0;
    for (int leg = 0; leg < 3; ++leg) {
        if (frozen_ || (stalled_ && *stalled_ == leg)) {
            continue;
        }
        const double move_m =
            std::clamp((targets_m_[leg] - positions_m_[leg]) * lag_fraction, -max_move_m, max_move_m);
        positions_m_[leg] += move_m;
    }
    drift_offset_m_[drift_actuator_] += drift_rate_m_s_ * dt_s;
}

kinematics::LegLengths SimulatedActuators::measured_m() {
    kinematics::LegLengths measured = positions_m_ + drift_offset_m_;
    for (int leg = 0; leg < 3; ++leg) {
        measured[leg] += model_.noise_sd_m * noise_(random_);
    }
    return measured;
}

bool SimulatedActuators::at_targets(double tolerance_m) const {
    return (targets_m_ - positions_m_).cwiseAbs().maxCoeff() <= tolerance_m;
}

}  // namespace talus::device
