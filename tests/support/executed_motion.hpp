#pragma once
// How the motion a simulated device executed (at its control rate, on its own clock) compares with what the
// host logged as commanded (the run's samples, on the run's clock): the one offset between the two clocks
// that fits best, the worst distance from the plan at that offset, and how far the offset that fits best
// wanders over the run (the timing error).
#include <filesystem>
#include <vector>

#include "talus/device/sim/simulated_device.hpp"
#include "talus/kinematics/pose.hpp"
#include "talus/sessions/logged_sample.hpp"

namespace talus::testing {

struct ExecutedTick {
    double time_s = 0.0;  // device time
    kinematics::LegLengths lengths_m = kinematics::LegLengths::Zero();
};

/// talus-devsim --record's file: "device_time_us,l1_um,l2_um,l3_um" then one line a control tick.
std::vector<ExecutedTick> read_execution_record(const std::filesystem::path& file);
std::vector<ExecutedTick> executed_ticks(const std::vector<device::ExecutedSample>& samples);

struct MotionMatch {
    double offset_s = 0.0;     // device time - run time, best fit over the whole run
    double max_error_m = 0.0;  // at that offset, the worst leg's worst distance from the commanded motion
    double worst_at_s = 0.0;   // the run time where it is
    /// The largest difference between the best offset of any half second and the whole run's.
    double max_timing_error_s = 0.0;
    /// The longest the executed motion stood still (within a micrometre) while the commanded one moved more
    /// than 20 micrometres: how a host stall shows when the device moves only on arrival.
    double longest_standstill_s = 0.0;
    std::size_t ticks = 0;  // executed ticks compared
};

/// Compares the executed ticks with the commanded samples (linear between them, as the device interpolates)
/// between the first and the last sample's time.
MotionMatch match_motion(const std::vector<ExecutedTick>& executed,
                         const std::vector<sessions::LoggedSample>& commanded);

}  // namespace talus::testing
