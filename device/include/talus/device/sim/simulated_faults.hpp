#pragma once
// What can be made to go wrong in the simulated device, so that every fault path can be exercised: faults
// an honest device has (a stall, a drifting sensor, a broken link), and lies a broken or hostile firmware
// tells on the wire, which the host must not believe.
#include <optional>
#include <string>
#include <string_view>

namespace talus::device {

enum class SimulatedFaultKind {
    kStall,       // one actuator stops moving (argument: actuator 1..3)
    kSilence,     // the device stops answering
    kGarble,      // every reply has a corrupted checksum
    kDrift,       // actuator 1's sensor drifts (argument: metres per second)
    kDelay,       // replies arrive late (argument: seconds)
    kDisconnect,  // the device goes away (the pty closes, the link breaks)
    // Lies: the device goes on moving and answering, but what it says is wrong.
    kAckAhead,              // every answer acknowledges the frame after the one it answers
    kAckStale,              // every answer acknowledges the last frame answered before the lie
    kFlood,                 // besides its answers, copies of its last answer, 200 a millisecond
    kSkipSetpoints,         // no answer to every Nth setpoint (argument: N; 1 skips all), heartbeats answered
    kFaultBitsWhileMoving,  // reports actuator_stall latched while it says it is moving, and keeps moving
    kClockBackwards,        // its clock (TIME_US) runs backwards from the lie on
    kClockJump,             // its clock jumps forward (argument: seconds)
    kAbsurdLengths,         // reports leg 1 at 10 m
    kIgnoreStop,            // answers an emergency stop in the state it is in, and goes on moving
    kMuteStop,              // never answers an emergency stop, and goes on moving
    kFreeze,                // no actuator moves any more; the lengths it reports are where they stopped
    kOffsetLength,          // reports leg 1 this far from where it is (argument: metres)
    kGarbleEvery,           // corrupts every Nth line it sends (argument: N; 2 corrupts half of them)
};

/// One fault to inject at a time after motion starts (the first setpoint), in device seconds.
struct ScheduledFault {
    SimulatedFaultKind kind = SimulatedFaultKind::kStall;
    double argument = 0.0;
    double at_s = 0.0;
};

/// "stall:2@1.5", "silence@3", "garble@0.5", "drift:0.002@1", "delay:0.3@2", "disconnect@4", "ack-ahead@1",
/// "ack-stale@1", "flood@1", "skip-setpoints:2@1", "fault-bits-while-moving@1", "clock-backwards@1",
/// "clock-jump:5@1", "absurd-lengths@1", "ignore-stop@0", "mute-stop@0", "freeze@1", "offset-length:0.01@2",
/// "garble-every:2@1".
/// Throws std::invalid_argument naming what is wrong.
ScheduledFault parse_scheduled_fault(std::string_view text);
std::string fault_kind_name(SimulatedFaultKind kind);
/// Every kind, as --fault takes them: "stall:ACTUATOR, silence, ..." (for usage texts).
std::string fault_kind_usage();

}  // namespace talus::device
