#pragma once
// What an emergency stop or a fault leaves behind: the device halted, and possibly the patient's ankle held
// where it stopped. Nothing may home the platform or start a run until someone has looked at the patient
// and said so (RunService::acknowledge): one click on Start must not clear a stalled actuator and move the
// platform again as if nothing had happened.
#include <cstdint>
#include <optional>
#include <string>

namespace talus::clinic {

struct StopLatch {
    enum class Cause {
        kEmergencyStop,  // the clinician (or a key) halted a run or a homing move
        kDeviceFault,    // the device, the link or the host's checks halted it
    };
    Cause cause = Cause::kEmergencyStop;
    /// The host halted the device and the device did not confirm it (a fault, kDeviceFault): the platform
    /// may still move, and the clinician is told to use the hardware stop before anything else.
    bool halt_unconfirmed = false;
    /// True when it came during a homing move (no run was recorded), false during a run.
    bool during_homing = false;
    /// The device layer's words for a fault; empty for an emergency stop.
    std::string reason;
    /// The run it ended, when it ended one.
    std::optional<std::int64_t> run_id;
    /// Where in the plan it happened (session seconds), for a run.
    double plan_time_s = 0.0;
};

}  // namespace talus::clinic
