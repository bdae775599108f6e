#pragma once
// What can be made to go wrong in the simulated device, so that every fault path can be exercised.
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
};

/// One fault to inject at a time after motion starts (the first setpoint), in device seconds.
struct ScheduledFault {
    SimulatedFaultKind kind = SimulatedFaultKind::kStall;
    double argument = 0.0;
    double at_s = 0.0;
};

/// "stall:2@1.5", "silence@3", "garble@0.5", "drift:0.002@1", "delay:0.3@2", "disconnect@4".
/// Throws std::invalid_argument naming what is wrong.
ScheduledFault parse_scheduled_fault(std::string_view text);
std::string fault_kind_name(SimulatedFaultKind kind);

}  // namespace talus::device
