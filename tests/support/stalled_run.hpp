#pragma once
// One run of a plan against talus-devsim on its pseudo-terminal, with this process (the host) stopped on
// purpose for `stall` every `interval` (HostStaller; a zero stall: not at all), and what the simulated
// actuators executed (its
// --record, with ideal drives: --lag-ms 0) compared with what the host commanded. The device runs in its own
// process on its own clock, as a controller would; protocol_version picks talus-devsim's (1 or 2).
#include <chrono>
#include <filesystem>

#include "support/executed_motion.hpp"
#include "talus/device/streaming/streamer.hpp"
#include "talus/sessions/session_plan.hpp"

namespace talus::testing {

struct StalledRun {
    device::StreamOutcome outcome;
    MotionMatch match;
    std::size_t samples = 0;  // logged
    double first_sample_s = 0.0;
    double last_sample_s = 0.0;
};

StalledRun run_stalled_on_devsim(int protocol_version, const sessions::SessionPlan& plan,
                                 std::chrono::milliseconds stall, std::chrono::milliseconds interval,
                                 const std::string& name);

}  // namespace talus::testing
