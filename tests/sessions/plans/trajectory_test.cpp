// Trajectories: from neutral back to neutral, no jump in position or velocity anywhere (checked
// numerically on every pair of samples), peak speeds as asked, warm-up, keyframe timing.
#include "talus/sessions/trajectory.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "support/plans.hpp"
#include "support/profiles.hpp"
#include "talus/kinematics/angles.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/sessions/plan_json.hpp"

namespace talus::sessions {
namespace {

using kinematics::degrees;

const kinematics::Mechanism& mechanism() {
    static const kinematics::Mechanism built =
        kinematics::make_mechanism(testing::well_conditioned_profile());
    return built;
}

SessionPlan every_kind_of_plan() {
    return parse_plan(R"({"format": "talus-plan", "version": 1, "name": "all", "warm_up": {"repetitions": 1,
      "range_fraction": 0.5}, "transition_speed_deg_s": 8, "exercises": [
        {"movement": "dorsiflexion", "from_deg": -15, "to_deg": 20, "speed_deg_s": 10, "repetitions": 2,
         "hold_s": 0.5, "rest_s": 1},
        {"movement": "eversion", "from_deg": -5, "to_deg": 12, "speed_deg_s": 8, "repetitions": 2, "profile": "cosine"},
        {"movement": "abduction", "from_deg": -6, "to_deg": 6, "speed_deg_s": 6, "repetitions": 2,
         "profile": "trapezoid", "accel_deg_s2": 20},
        {"movement": "circumduction", "dorsiflexion_deg": [-10, 12], "eversion_deg": [-4, 9], "speed_deg_s": 9,
         "repetitions": 2, "hold_s": 0.3},
        {"movement": "keyframes", "keyframes": [{"theta_deg": 5, "time_s": 0},
                                                {"psi_deg": 2, "theta_deg": 10, "phi_deg": -3, "time_s": 3},
                                                {"theta_deg": -5, "phi_deg": 6, "time_s": 8}], "repetitions": 2}]})");
}

double peak_speed_deg_s(const Trajectory& trajectory, int exercise) {
    double peak = 0.0;
    for (const TrajectorySample& sample : trajectory.samples) {
        if (sample.exercise_index == exercise && sample.phase == SamplePhase::kMove) {
            peak = std::max(peak, degrees(sample.angular_velocity_rad_s.norm()));
        }
    }
    return peak;
}

TEST(Trajectory, StartsAndEndsAtNeutralAtRest) {
    const Trajectory trajectory =
        expand_plan(every_kind_of_plan(), mechanism(), kinematics::FootSide::kRight);
    ASSERT_GT(trajectory.samples.size(), 100u);
    for (const TrajectorySample* sample : {&trajectory.samples.front(), &trajectory.samples.back()}) {
        EXPECT_LT(sample->angles_rad.norm(), 1e-12);
        EXPECT_LT(sample->angular_velocity_rad_s.norm(), 1e-12);
        EXPECT_LT(sample->leg_speeds_m_s.norm(), 1e-12);
    }
    EXPECT_DOUBLE_EQ(trajectory.samples.front().t_s, 0.0);
}

TEST(Trajectory, NoJumpInPositionOrVelocityAnywhere) {
    const Trajectory trajectory =
        expand_plan(every_kind_of_plan(), mechanism(), kinematics::FootSide::kRight);
    const double dt = 1.0 / trajectory.rate_hz;
    // The plan's fastest motion is 10 deg/s; a minimum-jerk, cosine or 20 deg/s^2 trapezoid move of these
    // sizes never accelerates by more than ~60 deg/s^2. A jump would show as a step many times larger.
    const double max_step_deg = 10.0 * dt * 1.01;
    const double max_velocity_step_deg_s = 60.0 * dt;
    for (std::size_t k = 0; k + 1 < trajectory.samples.size(); ++k) {
        const TrajectorySample& a = trajectory.samples[k];
        const TrajectorySample& b = trajectory.samples[k + 1];
        ASSERT_NEAR(b.t_s - a.t_s, dt, 1e-9) << "at sample " << k;
        const Eigen::Vector3d step_deg = (b.angles_rad - a.angles_rad) * (180.0 / std::numbers::pi);
        ASSERT_LE(step_deg.norm(), max_step_deg) << "position jump at t = " << a.t_s << " in exercise "
                                                 << a.exercise_index << " phase " << phase_name(a.phase);
        const Eigen::Vector3d velocity_step =
            (b.angular_velocity_rad_s - a.angular_velocity_rad_s) * (180.0 / std::numbers::pi);
        ASSERT_LE(velocity_step.norm(), max_velocity_step_deg_s) << "velocity jump at t = " << a.t_s;
        // The reported velocity is the derivative of the reported position (trapezoidal rule).
        const Eigen::Vector3d mean_velocity = (a.angular_velocity_rad_s + b.angular_velocity_rad_s) / 2.0;
        ASSERT_LE(((b.angles_rad - a.angles_rad) / dt - mean_velocity).norm(), 2e-3) << "at t = " << a.t_s;
        // And the leg speeds are the derivative of the leg lengths.
        const Eigen::Vector3d mean_leg_speed = (a.leg_speeds_m_s + b.leg_speeds_m_s) / 2.0;
        ASSERT_LE(((b.lengths_m - a.lengths_m) / dt - mean_leg_speed).cwiseAbs().maxCoeff(), 2e-5)
            << "at t = " << a.t_s;
    }
}

TEST(Trajectory, PeakSpeedIsTheExercisesSpeedForEveryProfile) {
    const Trajectory trajectory =
        expand_plan(every_kind_of_plan(), mechanism(), kinematics::FootSide::kRight);
    EXPECT_NEAR(peak_speed_deg_s(trajectory, 0), 10.0, 0.05);  // minimum jerk
    EXPECT_NEAR(peak_speed_deg_s(trajectory, 1), 8.0, 0.05);   // cosine
    EXPECT_NEAR(peak_speed_deg_s(trajectory, 2), 6.0, 0.05);   // trapezoid cruise
    EXPECT_LE(peak_speed_deg_s(trajectory, 3), 9.0 + 1e-9);    // circumduction: at most
    EXPECT_GT(peak_speed_deg_s(trajectory, 3), 9.0 * 0.8);
}

TEST(Trajectory, TrapezoidAcceleratesAtItsAcceleration) {
    const Trajectory trajectory =
        expand_plan(every_kind_of_plan(), mechanism(), kinematics::FootSide::kRight);
    double max_accel = 0.0;
    for (std::size_t k = 0; k + 1 < trajectory.samples.size(); ++k) {
        const TrajectorySample& a = trajectory.samples[k];
        const TrajectorySample& b = trajectory.samples[k + 1];
        if (a.exercise_index == 2 && a.phase == SamplePhase::kMove && b.phase == SamplePhase::kMove) {
            max_accel =
                std::max(max_accel, degrees((b.angular_velocity_rad_s - a.angular_velocity_rad_s).norm()) *
                                        trajectory.rate_hz);
        }
    }
    EXPECT_NEAR(max_accel, 20.0, 0.5);
}

TEST(Trajectory, SingleAxisRepetitionReachesBothEndsAndHolds) {
    const Trajectory trajectory =
        expand_plan(every_kind_of_plan(), mechanism(), kinematics::FootSide::kRight);
    double lowest = 0.0;
    double highest = 0.0;
    int hold_samples = 0;
    for (const TrajectorySample& sample : trajectory.samples) {
        if (sample.exercise_index == 0 && sample.repetition == 1) {
            lowest = std::min(lowest, degrees(sample.angles_rad[kinematics::kTheta]));
            highest = std::max(highest, degrees(sample.angles_rad[kinematics::kTheta]));
            EXPECT_NEAR(sample.angles_rad[kinematics::kPsi], 0.0, 1e-12);
            hold_samples += sample.phase == SamplePhase::kHold ? 1 : 0;
        }
    }
    EXPECT_NEAR(lowest, -15.0, 1e-9);
    EXPECT_NEAR(highest, 20.0, 1e-9);
    EXPECT_EQ(hold_samples, 100);  // 0.5 s at each end at 100 Hz
}

TEST(Trajectory, WarmUpRepetitionsUseTheReducedRange) {
    const Trajectory trajectory =
        expand_plan(every_kind_of_plan(), mechanism(), kinematics::FootSide::kRight);
    double warm_up_highest = 0.0;
    for (const TrajectorySample& sample : trajectory.samples) {
        if (sample.exercise_index == 0 && sample.repetition == 0) {
            warm_up_highest = std::max(warm_up_highest, degrees(sample.angles_rad[kinematics::kTheta]));
        }
    }
    EXPECT_NEAR(warm_up_highest, 10.0, 1e-9);
}

TEST(Trajectory, KeyframesAreReachedAtTheirTimes) {
    SessionPlan plan = every_kind_of_plan();
    plan.warm_up.reset();
    const Trajectory trajectory = expand_plan(plan, mechanism(), kinematics::FootSide::kRight);
    const ExerciseSpan& span = trajectory.exercises[4];
    // The first repetition's movement starts, at the first keyframe, when the glide there ends.
    auto first_move = std::find_if(trajectory.samples.begin() + span.first_sample, trajectory.samples.end(),
                                   [](const TrajectorySample& s) { return s.phase == SamplePhase::kMove; });
    ASSERT_NE(first_move, trajectory.samples.end());
    const std::size_t start = static_cast<std::size_t>(first_move - trajectory.samples.begin());
    const TrajectorySample& at_second = trajectory.samples[start + 300];
    // The keyframe is the foot's pose; on the platform a right foot's abduction is -psi.
    const kinematics::Angles clinical = kinematics::clinical_angles(at_second.angles_rad, trajectory.side);
    EXPECT_NEAR(degrees(clinical[0]), 2.0, 1e-9);
    EXPECT_NEAR(degrees(at_second.angles_rad[0]), -2.0, 1e-9);
    EXPECT_NEAR(degrees(clinical[1]), 10.0, 1e-9);
    EXPECT_NEAR(degrees(clinical[2]), -3.0, 1e-9);
    EXPECT_LT(at_second.angular_velocity_rad_s.norm(), 1e-12);
    const TrajectorySample& at_third = trajectory.samples[start + 800];
    EXPECT_NEAR(degrees(at_third.angles_rad[1]), -5.0, 1e-9);
    EXPECT_NEAR(degrees(at_third.angles_rad[2]), 6.0, 1e-9);
}

TEST(Trajectory, ExerciseSpansCoverEverySampleInOrder) {
    const Trajectory trajectory =
        expand_plan(every_kind_of_plan(), mechanism(), kinematics::FootSide::kRight);
    ASSERT_EQ(trajectory.exercises.size(), 5u);
    EXPECT_EQ(trajectory.exercises.front().first_sample, 0u);
    EXPECT_EQ(trajectory.exercises.back().end_sample, trajectory.samples.size());
    for (std::size_t i = 0; i < trajectory.exercises.size(); ++i) {
        const ExerciseSpan& span = trajectory.exercises[i];
        if (i > 0) {
            EXPECT_EQ(span.first_sample, trajectory.exercises[i - 1].end_sample);
        }
        for (std::size_t k = span.first_sample; k < span.end_sample; ++k) {
            ASSERT_EQ(trajectory.samples[k].exercise_index, static_cast<int>(i));
        }
    }
    EXPECT_NEAR(plan_duration_s(every_kind_of_plan()), trajectory.duration_s(), 1e-9);
}

TEST(Trajectory, MinimumJerkDurationFollowsFromSpeed) {
    // 35 degrees at a peak of 10 deg/s: 1.875 * 3.5 s, rounded up to whole samples, there and back.
    SessionPlan plan = testing::single_exercise_plan(Movement::kDorsiflexion, 0, 35, 10);
    plan.transition_speed_deg_s = 10;
    const double move_s = std::ceil(1.875 * 3.5 * 100 - 1e-9) / 100;
    EXPECT_NEAR(plan_duration_s(plan), 2 * move_s, 1e-9);
}

TEST(Trajectory, RateSetsTheSamplePeriod) {
    SessionPlan plan = testing::single_exercise_plan(Movement::kEversion, 0, 10, 5);
    plan.rate_hz = 500;
    const Trajectory trajectory = expand_plan(plan, mechanism(), kinematics::FootSide::kRight);
    EXPECT_NEAR(trajectory.samples[1].t_s, 0.002, 1e-12);
}

TEST(Trajectory, TrapezoidThatCannotMeetAKeyframeTimeNamesTheKeyframe) {
    // Refused as the file is read (check_plan lays the plan out), and again by a hand-built plan's expansion.
    const std::string text = R"({"format": "talus-plan", "version": 1, "name": "k", "exercises": [
        {"movement": "keyframes", "profile": "trapezoid", "accel_deg_s2": 5,
         "keyframes": [{"time_s": 0}, {"theta_deg": 20, "time_s": 1}]}]})";
    SessionPlan plan = parse_plan(R"({"format": "talus-plan", "version": 1, "name": "k", "exercises": [
        {"movement": "keyframes", "profile": "trapezoid", "accel_deg_s2": 5,
         "keyframes": [{"time_s": 0}, {"theta_deg": 20, "time_s": 5}]}]})");
    plan.exercises[0].keyframes[1].time_s = 1;
    for (const bool from_text : {true, false}) {
        try {
            if (from_text) {
                parse_plan(text);
            } else {
                expand_plan(plan, mechanism(), kinematics::FootSide::kRight);
            }
            ADD_FAILURE() << "accepted";
        } catch (const PlanError& error) {
            EXPECT_EQ(error.path(), "exercises[0].keyframes[1].time_s");
            EXPECT_NE(std::string(error.what()).find("needs at least 4"), std::string::npos) << error.what();
        }
    }
}

TEST(Trajectory, InvalidHandBuiltPlanIsRefused) {
    SessionPlan plan = testing::single_exercise_plan(Movement::kEversion, 0, 10, 5);
    plan.exercises[0].repetitions = 0;
    EXPECT_THROW(expand_plan(plan, mechanism(), kinematics::FootSide::kRight), PlanError);
}

}  // namespace
}  // namespace talus::sessions
