// The measured motion must follow the commanded one, also when it is smaller than the tracking bound.
#include "talus/device/safety/motion_following.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace talus::device {
namespace {

const kinematics::LegLengths kNeutral_m{0.22, 0.22, 0.22};

/// Leg 1 commanded along a sine of amplitude_m; the others held.
kinematics::LegLengths commanded_at(double t_s, double amplitude_m) {
    kinematics::LegLengths lengths = kNeutral_m;
    lengths[0] += amplitude_m * std::sin(2.0 * std::numbers::pi * 0.25 * t_s);
    return lengths;
}

/// Feeds `seconds` at 100 Hz; measured(t, commanded) says what the device reports.
template <class Measured>
std::optional<MotionNotFollowed> play(MotionFollowing& following, double seconds, double amplitude_m,
                                      Measured measured) {
    for (int tick = 0; tick < static_cast<int>(seconds * 100.0); ++tick) {
        const double t_s = tick * 0.01;
        const kinematics::LegLengths commanded = commanded_at(t_s, amplitude_m);
        if (std::optional<MotionNotFollowed> missed =
                following.add(t_s, commanded, measured(t_s, commanded))) {
            return missed;
        }
    }
    return following.judge_rest();
}

TEST(MotionFollowing, APlatformThatNeverMovesIsCaughtInAMotionSmallerThanTheTrackingBound) {
    MotionFollowing following;
    // +-0.8 mm: never 3 mm from the command, which the tracking bound alone would accept.
    const auto missed =
        play(following, 8.0, 0.0008, [](double, const kinematics::LegLengths&) { return kNeutral_m; });
    ASSERT_TRUE(missed.has_value());
    EXPECT_EQ(missed->leg, 0);
    EXPECT_NEAR(missed->followed_fraction, 0.0, 1e-9);
    EXPECT_NEAR(missed->commanded_excursion_m, 0.0016, 1e-4);
}

TEST(MotionFollowing, AnHonestDriveWithLagAndNoiseFollows) {
    MotionFollowing following;
    std::mt19937 random(3);
    std::normal_distribution<double> noise(0.0, 10e-6);
    const auto missed = play(following, 20.0, 0.0008, [&](double t_s, const kinematics::LegLengths&) {
        // 300 ms behind: a quarter of a period, where a least-squares slope would have said 0 %.
        kinematics::LegLengths measured = commanded_at(t_s - 0.3, 0.0008);
        for (int leg = 0; leg < 3; ++leg) {
            measured[leg] += noise(random);
        }
        return measured;
    });
    EXPECT_FALSE(missed.has_value()) << "leg " << missed->leg + 1 << " " << missed->followed_fraction;
}

TEST(MotionFollowing, ALegThatMakesAThirdOfItsMotionDoesNotFollow) {
    MotionFollowing following;
    const auto missed = play(following, 8.0, 0.005, [](double, const kinematics::LegLengths& commanded) {
        kinematics::LegLengths measured = commanded;
        measured[0] = kNeutral_m[0] + (commanded[0] - kNeutral_m[0]) / 3.0;
        return measured;
    });
    ASSERT_TRUE(missed.has_value());
    EXPECT_NEAR(missed->followed_fraction, 1.0 / 3.0, 1e-6);
}

TEST(MotionFollowing, AMotionBelowWhatCanBeJudgedIsNotJudged) {
    MotionFollowing following;
    // 0.2 mm of travel: within a real sensor's noise and a drive's dead band.
    const auto missed =
        play(following, 8.0, 0.0001, [](double, const kinematics::LegLengths&) { return kNeutral_m; });
    EXPECT_FALSE(missed.has_value());
}

TEST(MotionFollowing, AStallLateInALongRunIsCaughtInItsOwnWindow) {
    MotionFollowing following;
    const auto missed =
        play(following, 40.0, 0.0015, [](double t_s, const kinematics::LegLengths& commanded) {
            return t_s < 30.0 ? commanded : commanded_at(30.0, 0.0015);  // stops moving at 30 s
        });
    ASSERT_TRUE(missed.has_value());
    EXPECT_LT(missed->followed_fraction, 0.5);
}

}  // namespace
}  // namespace talus::device
