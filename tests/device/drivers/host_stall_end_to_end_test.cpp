// The proof that the device keeps the time: a run against talus-devsim (its own process, its own clock)
// while a child process stops this one, the host, for 50 ms every 150 ms. What the simulated actuators
// executed (talus-devsim --record) is compared with what the host commanded: under protocol version 2 the
// same motion within micrometres and on time within the device's control tick (1 ms), under version 1 the
// stalls in it. Judged on the recorded motion, never on wall time.
#include <gtest/gtest.h>

#include "support/plans.hpp"
#include "support/stalled_run.hpp"

namespace talus::device {
namespace {

constexpr std::chrono::milliseconds kStall{50};
constexpr std::chrono::milliseconds kInterval{150};

TEST(HostStallEndToEnd, VersionTwoExecutesThePlanExactlyWhereVersionOneShowsTheStalls) {
    const sessions::SessionPlan plan = testing::gentle_plan(1);
    const testing::StalledRun v2 = testing::run_stalled_on_devsim(2, plan, kStall, kInterval, "v2");
    const testing::StalledRun v1 = testing::run_stalled_on_devsim(1, plan, kStall, kInterval, "v1");
    RecordProperty("v2_max_error_um", std::to_string(v2.match.max_error_m * 1e6));
    RecordProperty("v2_timing_error_ms", std::to_string(v2.match.max_timing_error_s * 1e3));
    RecordProperty("v1_max_error_um", std::to_string(v1.match.max_error_m * 1e6));
    RecordProperty("v1_timing_error_ms", std::to_string(v1.match.max_timing_error_s * 1e3));
    RecordProperty("v2_longest_standstill_ms", std::to_string(v2.match.longest_standstill_s * 1e3));
    RecordProperty("v1_longest_standstill_ms", std::to_string(v1.match.longest_standstill_s * 1e3));

    RecordProperty("v2_worst_at_s", std::to_string(v2.match.worst_at_s));
    RecordProperty("run_from_s", std::to_string(v2.first_sample_s));
    RecordProperty("run_to_s", std::to_string(v2.last_sample_s));
    ASSERT_EQ(v2.outcome.outcome, sessions::RunOutcome::kCompleted) << v2.outcome.reason;
    EXPECT_GT(v2.outcome.progress.max_lateness_ms, 40.0);  // the host really was stopped
    EXPECT_GT(v2.match.ticks, 2000u);
    EXPECT_LT(v2.match.max_error_m, 10e-6);  // 1 to 5 um seen: the wire's rounding, the clock's slew
    EXPECT_LE(v2.match.max_timing_error_s, 0.001);
    EXPECT_LE(v2.match.longest_standstill_s, 0.0021);  // never still while the plan moves, beyond a tick

    ASSERT_EQ(v1.outcome.outcome, sessions::RunOutcome::kCompleted) << v1.outcome.reason;
    EXPECT_GT(v1.outcome.progress.max_lateness_ms, 40.0);
    EXPECT_GT(v1.match.max_error_m, 50e-6);
    EXPECT_GE(v1.match.longest_standstill_s, 0.040);  // the platform stood still while the host did
}

}  // namespace
}  // namespace talus::device
