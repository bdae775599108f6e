#pragma once
// The last check before a setpoint leaves for an actuator, independent of whatever planned it: finite
// lengths, inside the stroke, not faster than the actuators may go, in increasing time, and (when given a
// mechanism) a pose the platform can take whose actuator forces, under the loads of a session
// (kinematics::session_leg_force), stay within the rating. The first setpoint after a (re)home must start
// where the legs were last measured.
#include <optional>
#include <string>

#include "talus/device/drivers/setpoint.hpp"
#include "talus/device/safety/safety_limits.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/sessions/setpoint_tolerances.hpp"

namespace talus::device {

class SafetyLimiter {
  public:
    /// Speeds are compared with a small allowance for the micrometre rounding on the wire (plan validation
    /// holds every pair of samples to the same one).
    static constexpr double kSpeedAllowance = sessions::kSetpointSpeedAllowance;
    /// How far from the last measured lengths the first setpoint may be, in seconds at full speed.
    static constexpr double kFirstStepWindow_s = 0.02;

    SafetyLimiter() = default;
    SafetyLimiter(SafetyLimits limits, std::optional<kinematics::Mechanism> mechanism);

    /// nullopt when the setpoint may leave (and it becomes the one the next is compared with), otherwise
    /// one sentence saying which limit it breaks and by how much.
    std::optional<std::string> check(const Setpoint& setpoint);
    /// What check would say, changing nothing: for a caller that makes up its setpoints as it goes (a jog)
    /// and holds rather than send one that would be refused.
    std::optional<std::string> preview(const Setpoint& setpoint) const;
    /// Where the legs were last measured; the next setpoint is checked against it when no setpoint preceded.
    void note_measured(const kinematics::LegLengths& lengths_m);
    /// After homing, a reset or an emergency stop: motion starts again from the measured lengths.
    void forget_previous_setpoint() { previous_.reset(); }
    /// After the queued future was discarded (protocol version 2): the next setpoint follows this one.
    void continue_from(const Setpoint& setpoint) { previous_ = setpoint; }
    const SafetyLimits& limits() const { return limits_; }

  private:
    std::optional<std::string> check_stroke(const Setpoint& setpoint) const;
    std::optional<std::string> check_speed(const Setpoint& setpoint) const;
    std::optional<std::string> check_workspace(const Setpoint& setpoint);
    /// The profile's force rating against the worst leg force of a session at the solved pose.
    std::optional<std::string> check_force(const Setpoint& setpoint,
                                           const kinematics::Angles& angles_rad) const;

    SafetyLimits limits_;
    std::optional<kinematics::Mechanism> mechanism_;
    std::optional<Setpoint> previous_;
    std::optional<kinematics::LegLengths> measured_m_;
    kinematics::Angles last_angles_rad_ = kinematics::Angles::Zero();  // warm start for forward kinematics
};

}  // namespace talus::device
