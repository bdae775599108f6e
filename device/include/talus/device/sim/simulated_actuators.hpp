#pragma once
// Three simulated linear actuators: each tracks its target with a first-order lag (time constant tau) and
// never faster than its speed limit; the sensors add a little Gaussian noise. Faults: an actuator that
// stalls (stops moving), and a sensor that drifts (its reading walks away from the true length).
#include <optional>
#include <random>

#include "talus/kinematics/pose.hpp"

namespace talus::device {

struct ActuatorModel {
    double stroke_min_m = 0.0;
    double stroke_max_m = 0.0;
    double max_speed_m_s = 0.0;
    double lag_time_constant_s = 0.015;  // 0: an ideal drive that follows its command exactly
    double noise_sd_m = 2e-6;
    unsigned seed = 1;
};

class SimulatedActuators {
  public:
    SimulatedActuators(ActuatorModel model, const kinematics::LegLengths& initial_m);

    void set_targets(const kinematics::LegLengths& targets_m);
    /// Stops where they are now (the targets become the positions).
    void halt();
    /// Integrates dt_s of device time, at most 1 ms per step so the lag stays accurate.
    void advance(double dt_s);
    /// Moves at speed_fraction of the limit (homing) until told otherwise; 1 is the normal speed.
    void set_speed_fraction(double speed_fraction) { speed_fraction_ = speed_fraction; }

    const kinematics::LegLengths& positions_m() const { return positions_m_; }
    const kinematics::LegLengths& targets_m() const { return targets_m_; }
    /// What the sensors read: position + drift + noise.
    kinematics::LegLengths measured_m();
    bool at_targets(double tolerance_m) const;

    void stall(std::optional<int> actuator) { stalled_ = actuator; }
    /// Every actuator stops moving where it is (a drive that lost power, or a brake that stayed on).
    void freeze() { frozen_ = true; }
    /// Sensor drift of one actuator, in m/s of device time (0 stops the walk; the offset stays).
    void drift(int actuator, double rate_m_s) {
        drift_actuator_ = actuator;
        drift_rate_m_s_ = rate_m_s;
    }

  private:
    void step(double dt_s);

    ActuatorModel model_;
    kinematics::LegLengths positions_m_;
    kinematics::LegLengths targets_m_;
    kinematics::LegLengths drift_offset_m_ = kinematics::LegLengths::Zero();
    double speed_fraction_ = 1.0;
    std::optional<int> stalled_;
    bool frozen_ = false;
    int drift_actuator_ = 0;
    double drift_rate_m_s_ = 0.0;
    std::mt19937 random_;
    std::normal_distribution<double> noise_{0.0, 1.0};
};

}  // namespace talus::device
