// The pieces the streamer paces and reads the plan with, checked without timing anything.
#include <thread>

#include <gtest/gtest.h>

#include "support/plans.hpp"
#include "support/profiles.hpp"
#include "talus/device/streaming/glide.hpp"
#include "talus/device/streaming/pacer.hpp"
#include "talus/device/streaming/rate_ramp.hpp"
#include "talus/device/streaming/trajectory_cursor.hpp"
#include "talus/kinematics/device_pose.hpp"
#include "talus/kinematics/inverse_kinematics_geometric.hpp"

namespace talus::device {
namespace {

TEST(Pacer, DeadlinesComeFromTheIndexSoThirtyMinutesDoNotDrift) {
    Pacer pacer(1.0 / 500.0);
    const auto start = Pacer::Clock::time_point{} + std::chrono::hours(1);
    pacer.start(start);
    const std::int64_t ticks = 30 * 60 * 500;
    EXPECT_EQ(pacer.deadline_of(ticks) - start, std::chrono::minutes(30));
    EXPECT_EQ(pacer.deadline_of(1) - start, std::chrono::microseconds(2000));
    Pacer scaled(0.01, 4.0);  // time-scaled: a 10 ms tick every 2.5 ms of wall time
    scaled.start(start);
    EXPECT_EQ(scaled.deadline_of(400) - start, std::chrono::seconds(1));
}

TEST(Pacer, AThreadThatWakesLateSkipsTheMissedTicksInsteadOfBunchingThem) {
    Pacer pacer(0.01);
    pacer.start(Pacer::Clock::now() - std::chrono::milliseconds(500));
    const Pacer::Tick tick = pacer.wait_next();
    EXPECT_GE(tick.skipped, 49);
    EXPECT_GE(tick.lateness, std::chrono::milliseconds(500));
    EXPECT_EQ(tick.index, tick.skipped);
    EXPECT_FALSE(tick.interrupted);
}

TEST(Pacer, InterruptWakesTheWaitEarly) {
    Pacer pacer(10.0);  // the next tick is 10 s away
    pacer.start(Pacer::Clock::now());
    pacer.wait_next();  // tick 0 is due at once
    pacer.interrupt();
    const Pacer::Tick tick = pacer.wait_next();
    EXPECT_TRUE(tick.interrupted);
}

TEST(Pacer, WithASpinMarginNoTickComesBeforeItsDeadline) {
    Pacer pacer(0.002, 1.0, std::chrono::microseconds(300));
    pacer.start(Pacer::Clock::now());
    for (int i = 0; i < 50; ++i) {
        const Pacer::Tick tick = pacer.wait_next();
        ASSERT_GE(tick.woke, tick.deadline) << "tick " << tick.index;
        ASSERT_FALSE(tick.interrupted);
    }
}

TEST(Pacer, InterruptWakesATickThatIsSpinning) {
    // A margin larger than a quarter period is cut to it: 2.5 s of the 10 s period. Started 7.6 s ago,
    // tick 1 is due in 2.4 s: its wait begins in the spinning part.
    Pacer pacer(10.0, 1.0, std::chrono::seconds(9));
    pacer.start(Pacer::Clock::now() - std::chrono::milliseconds(7600));
    pacer.wait_next();
    std::thread interrupter([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        pacer.interrupt();
    });
    const Pacer::Tick tick = pacer.wait_next();
    interrupter.join();
    EXPECT_TRUE(tick.interrupted);  // woken before its deadline, so by the interrupt
}

TEST(RateRamp, IsSmoothAndEndsWhereItSays) {
    const RateRamp ramp(1.0, 0.0, 2.0, 0.5);
    EXPECT_DOUBLE_EQ(ramp.at(1.0), 1.0);
    EXPECT_DOUBLE_EQ(ramp.at(2.25), 0.5);
    EXPECT_DOUBLE_EQ(ramp.at(2.5), 0.0);
    EXPECT_FALSE(ramp.done(2.4));
    EXPECT_TRUE(ramp.done(2.5));
    // Zero slope at both ends: the smoothstep.
    EXPECT_NEAR(ramp.at(2.0 + 1e-4), 1.0, 1e-6);
    EXPECT_NEAR(ramp.at(2.5 - 1e-4), 0.0, 1e-6);
}

TEST(TrajectoryCursor, IsExactOnTheGridInterpolatesBetweenAndClampsOutside) {
    const kinematics::Mechanism mechanism = testing::default_mechanism();
    const sessions::Trajectory trajectory =
        sessions::expand_plan(testing::dorsiflexion_sweep_plan(), mechanism, kinematics::FootSide::kRight);
    TrajectoryCursor cursor(trajectory);
    const auto& samples = trajectory.samples;
    const std::size_t i = samples.size() / 3;
    EXPECT_EQ(cursor.at(samples[i].t_s).lengths_m, samples[i].lengths_m);
    const sessions::TrajectorySample between = cursor.at(0.5 * (samples[i].t_s + samples[i + 1].t_s));
    EXPECT_LT(
        (between.lengths_m - 0.5 * (samples[i].lengths_m + samples[i + 1].lengths_m)).cwiseAbs().maxCoeff(),
        1e-12);
    EXPECT_EQ(cursor.at(-1.0).lengths_m, samples.front().lengths_m);
    EXPECT_EQ(cursor.at(1e6).lengths_m, samples.back().lengths_m);
    EXPECT_EQ(cursor.at(samples[2].t_s).lengths_m, samples[2].lengths_m);  // reading backwards works too
}

TEST(Glide, StartsAndEndsAtRestOnRealPosesWithinItsSpeeds) {
    const kinematics::Mechanism mechanism = testing::default_mechanism();
    const kinematics::Angles from = kinematics::angles_from_degrees(0, 12, -4);
    const kinematics::Angles to = kinematics::Angles::Zero();
    const Glide glide(mechanism, from, to, 10.0, 0.025);
    EXPECT_GE(glide.duration_s(), std::numbers::pi / 2 * kinematics::radians(12) / kinematics::radians(10));
    EXPECT_LT(glide.at(0).angular_velocity_rad_s.norm(), 1e-12);
    EXPECT_LT(glide.at(glide.duration_s()).angular_velocity_rad_s.norm(), 1e-9);
    EXPECT_LT((glide.at(glide.duration_s()).angles_rad - to).norm(), 1e-12);
    double fastest_leg_m_s = 0.0;
    for (double t = 0.0; t <= glide.duration_s(); t += 0.01) {
        const sessions::TrajectorySample sample = glide.at(t);
        const kinematics::LegLengths ik = kinematics::inverse_kinematics_geometric(
            mechanism, kinematics::device_pose(mechanism, sample.angles_rad));
        ASSERT_LT((ik - sample.lengths_m).norm(), 1e-12);
        fastest_leg_m_s = std::max(fastest_leg_m_s, sample.leg_speeds_m_s.cwiseAbs().maxCoeff());
    }
    EXPECT_LT(fastest_leg_m_s, 0.025 * 1.2);  // the net-length bound, with room for the path's curvature
}

}  // namespace
}  // namespace talus::device
