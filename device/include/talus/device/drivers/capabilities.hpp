#pragma once
// What a connected device reports about itself: how fast it can be driven and how far its actuators go.
#include <cstdint>
#include <string>

#include "talus/kinematics/pose.hpp"

namespace talus::device {

struct Capabilities {
    std::string firmware;  // free text the device reports, for the run log
    double max_rate_hz = 0.0;
    double stroke_min_m = 0.0;
    double stroke_max_m = 0.0;
    double max_speed_m_s = 0.0;                                              // per actuator
    kinematics::LegLengths home_lengths_m = kinematics::LegLengths::Zero();  // where homing leaves the legs
    /// The protocol version the device speaks (device/PROTOCOL.md); 2 and later queue timed setpoints.
    int protocol_version = 1;
    /// Version 2: how many timed setpoints the device's queue holds, and how often it interpolates them.
    std::int64_t queue_depth = 0;
    double control_rate_hz = 0.0;
    bool has_timed_queue() const { return protocol_version >= 2; }
    /// Version 3: the device can be told to hold where the legs are, still homed: at the end of a motion of
    /// setpoints (no host timeout once the host goes), and out of an emergency stop with no latched fault (so
    /// a foot held at the end of its range can be jogged back without a reset and a homing move).
    bool can_hold_in_place() const { return protocol_version >= 3; }
};

}  // namespace talus::device
