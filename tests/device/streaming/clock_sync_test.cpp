#include "talus/device/streaming/clock_sync.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace talus::device {
namespace {

/// A device whose clock reads offset_s + (1 + drift) * host time, answering frames at rate_hz with a round
/// trip that is usually short and now and then long (a busy host, a late read).
struct DriftingDevice {
    double offset_s = 12.345;
    double drift = 50e-6;
    double device_at(double host_s) const { return offset_s + (1.0 + drift) * host_s; }
};

TEST(ClockSync, FindsTheOffsetAndTheDriftWithinItsOwnUncertainty) {
    const DriftingDevice device;
    ClockSync sync;
    std::mt19937 random(7);
    std::exponential_distribution<double> round_trip_s(1.0 / 0.002);
    std::uniform_real_distribution<double> where(0.0, 1.0);
    double worst_error_s = 0.0;
    for (int i = 0; i < 200 * 60; ++i) {  // a minute at 200 Hz
        const double sent_s = 0.005 * i;
        const double trip_s = 0.0002 + round_trip_s(random) + (i % 97 == 0 ? 0.05 : 0.0);
        const double stamped_at_s = sent_s + where(random) * trip_s;
        sync.add(sent_s, sent_s + trip_s, device.device_at(stamped_at_s));
        if (i > 200 * 5) {
            const double error_s = std::abs(sync.device_at(sent_s) - device.device_at(sent_s));
            worst_error_s = std::max(worst_error_s, error_s);
            ASSERT_LE(error_s, sync.uncertainty_s() + 1e-6) << "answer " << i;
        }
    }
    EXPECT_LT(worst_error_s, 0.0005);
    EXPECT_NEAR(sync.drift_ppm(), 50.0, 10.0);
    EXPECT_LT(sync.uncertainty_s(), 0.002);
    EXPECT_EQ(sync.answers(), 200u * 60u);
}

TEST(ClockSync, TakesTheRateAsOneUntilTheAnswersSpanASecond) {
    ClockSync sync;
    EXPECT_FALSE(sync.ready());
    sync.add(0.0, 0.001, 5.0005);
    ASSERT_TRUE(sync.ready());
    EXPECT_DOUBLE_EQ(sync.drift_ppm(), 0.0);
    EXPECT_NEAR(sync.device_at(0.5), 5.5, 1e-9);
    EXPECT_DOUBLE_EQ(sync.uncertainty_s(), 0.0005);
}

}  // namespace
}  // namespace talus::device
