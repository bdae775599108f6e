#pragma once
// One streamed setpoint as it is logged: what was commanded and, when the device reported it, what was
// measured. The measured pose is optional too: the streamer fills it when it ran forward kinematics.
#include <cstdint>
#include <optional>

#include "talus/kinematics/pose.hpp"
#include "talus/sessions/trajectory.hpp"

namespace talus::sessions {

struct LoggedSample {
    std::int64_t sequence = 0;  // 0, 1, 2, ... within the run; the key feedback is matched by
    TrajectorySample commanded;
    std::optional<kinematics::LegLengths> measured_lengths_m;
    std::optional<kinematics::Angles> measured_angles_rad;
};

/// Feedback that arrives after its setpoint was pushed: fills in the measured fields of that sample.
struct Measurement {
    std::int64_t sequence = 0;
    kinematics::LegLengths lengths_m = kinematics::LegLengths::Zero();
    std::optional<kinematics::Angles> angles_rad;
};

}  // namespace talus::sessions
