#pragma once
// Jogging: moving the platform by hand, one axis at a time, at a small capped speed, for as long as a
// control is held. A jog plays through the same streamer as a plan (the same driver, limiter, watchdog,
// feedback checks and log), with setpoints made up tick by tick instead of read from a trajectory.
//
// The device layer knows the platform, not the foot: a jog moves one of the platform's angles (psi, theta,
// phi) or, for service, one actuator's length. Which clinical direction that is, and which poses the
// patient may be taken to, is the caller's (clinic/): it answers check_step for every step before it is
// made.
#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include "talus/kinematics/pose.hpp"

namespace talus::device {

/// One held jog control.
struct JogMove {
    enum class Target { kAngle, kLeg };
    Target target = Target::kAngle;
    /// The platform's angle (0 psi, 1 theta, 2 phi) or the actuator (0, 1, 2).
    int index = 0;
    /// +1 or -1: the sign of the angle's or the length's change.
    int direction = 1;
    bool operator==(const JogMove&) const = default;
};

/// True for an index 0..2 and a direction of +1 or -1.
bool is_valid_jog_move(const JogMove& move);
/// "theta +", "leg 2 -": how the device's notes name a move.
std::string describe_jog_move(const JogMove& move);

/// Whether one step of a jog may be made: nullopt to make it, or why not (the pose is then held).
using JogStepCheck = std::function<std::optional<std::string>(const kinematics::Angles& from_rad,
                                                              const kinematics::Angles& to_rad)>;

struct JogSettings {
    /// The setpoint rate while jogging (held poses included: the device hears from the host every tick).
    double rate_hz = 100.0;
    /// A clinical axis moves at most this fast; slow enough for a patient to say stop in time.
    double angular_speed_deg_s = 5.0;
    /// A service jog moves one actuator at most this fast.
    double leg_speed_m_s = 0.002;
    /// A held control must be said again within this (wall time), or the jog stops: a console that hangs
    /// or loses its link to the control stops the motion as releasing it would.
    std::chrono::milliseconds hold_timeout{300};
    /// A device that is not ready (idle, faulted, or emergency-stopped where it cannot be released in
    /// place) is reset and homed only when this is set: a homing move with a foot strapped is not wanted.
    bool home_when_needed = false;
    /// Asked before every step; empty: every step the limiter allows.
    JogStepCheck check_step;
};

/// The highest jog speeds the streamer takes; faster is refused before anything moves.
inline constexpr double kMaxJogAngularSpeed_deg_s = 10.0;
inline constexpr double kMaxJogLegSpeed_m_s = 0.005;

}  // namespace talus::device
