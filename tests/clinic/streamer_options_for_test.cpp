// A run's streamer options come from its plan, in one place for the console and talus-cli.
#include "talus/clinic/streamer_options_for.hpp"

#include <gtest/gtest.h>

#include "support/plans.hpp"

namespace talus::clinic {
namespace {

TEST(StreamerOptionsFor, GlidesAtThePlansTransitionSpeed) {
    sessions::SessionPlan plan = testing::gentle_plan(1);
    plan.transition_speed_deg_s = 5.0;
    EXPECT_EQ(streamer_options_for(plan, 1.0).glide_angular_speed_deg_s, 5.0);
    plan.transition_speed_deg_s = 22.5;
    EXPECT_EQ(streamer_options_for(plan, 1.0).glide_angular_speed_deg_s, 22.5);
}

TEST(StreamerOptionsFor, RunsTheClockAtTheTimeScaleAndLeavesTheRestAsTheStreamerHasIt) {
    const device::StreamerOptions options = streamer_options_for(testing::gentle_plan(1), 4.0);
    const device::StreamerOptions defaults;
    EXPECT_EQ(options.time_scale, 4.0);
    EXPECT_EQ(options.watchdog_bound, defaults.watchdog_bound);
    EXPECT_EQ(options.tracking_error_max_m, defaults.tracking_error_max_m);
    EXPECT_EQ(options.home_even_when_ready, defaults.home_even_when_ready);
    EXPECT_EQ(options.glide_speed_fraction, defaults.glide_speed_fraction);
}

TEST(StreamerOptionsFor, TheQueueLeadRidesOutTheSameWallTimeAtAnyTimeScale) {
    const device::StreamerOptions defaults;
    EXPECT_EQ(streamer_options_for(testing::gentle_plan(1), 1.0).queue_lead_s, defaults.queue_lead_s);
    EXPECT_DOUBLE_EQ(streamer_options_for(testing::gentle_plan(1), 10.0).queue_lead_s,
                     10.0 * defaults.queue_lead_s);
    // A clock run slower than the wall's keeps the lead a patient's run has.
    EXPECT_EQ(streamer_options_for(testing::gentle_plan(1), 0.5).queue_lead_s, defaults.queue_lead_s);
}

}  // namespace
}  // namespace talus::clinic
