// Property: a plan the validator calls valid is never refused by the safety limiter. Random plans (every
// movement and motion profile, one-tick moves and keyframes, extreme speeds and accelerations, warm-ups,
// holds and rests, several rates and two speed limits) are validated; every valid one is fed sample by
// sample to the limiter as the streamer sends it, and a share of them is played on the simulated device,
// time-scaled, which must complete (or, when stopped on purpose, glide to neutral) with no refusal. The
// plans the validator refuses are counted, so that the test shows it generated both kinds. The seed is
// printed with every failure; TALUS_PROPERTY_SEED=N replays one.
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <random>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "support/scratch_run.hpp"
#include "talus/device/drivers/device_choice.hpp"
#include "talus/device/safety/safety_limiter.hpp"
#include "talus/device/streaming/glide.hpp"
#include "talus/device/streaming/streamer.hpp"
#include "talus/kinematics/device_profile_json.hpp"
#include "talus/resources/embedded_resources.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/plan_validation.hpp"

namespace talus::device {
namespace {

using sessions::Exercise;
using sessions::MotionProfile;
using sessions::Movement;
using sessions::SessionPlan;

constexpr double kTimeScale = 25.0;
constexpr double kLongestPlan_s = 6.0;  // plan time, so that a run takes a fraction of a second

unsigned seed_from_environment() {
    if (const char* text = std::getenv("TALUS_PROPERTY_SEED")) {
        return static_cast<unsigned>(std::strtoul(text, nullptr, 10));
    }
    return 20261215u;
}

/// Random plans that stay short but reach for every corner the validator has to get right.
class PlanGenerator {
  public:
    explicit PlanGenerator(unsigned seed) : random_(seed) {}

    SessionPlan plan() {
        SessionPlan plan;
        plan.name = "random";
        plan.rate_hz = pick({50.0, 60.0, 100.0, 100.0, 200.0, 250.0, 500.0});
        plan.transition_speed_deg_s = chance(0.2) ? pick({60.0, 120.0}) : uniform(5.0, 40.0);
        if (chance(0.3)) {
            plan.warm_up = sessions::WarmUp{integer(1, 2), uniform(0.05, 1.0)};
        }
        const int exercises = integer(1, 2);
        for (int i = 0; i < exercises; ++i) {
            plan.exercises.push_back(exercise(plan.rate_hz));
        }
        return plan;
    }

    double speed_limit_m_s() { return pick({0.05, 0.05, 0.02}); }
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(random_); }
    bool chance(double p) { return std::bernoulli_distribution(p)(random_); }

  private:
    int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(random_); }
    double pick(std::initializer_list<double> values) {
        return *(values.begin() + integer(0, static_cast<int>(values.size()) - 1));
    }

    /// Mostly inside the default device's clinical range; now and then a tiny range (a one-tick move).
    double extent_deg() { return chance(0.25) ? uniform(0.05, 0.8) : uniform(1.0, 15.0); }
    double speed_deg_s() { return chance(0.3) ? pick({60.0, 90.0, 120.0}) : uniform(2.0, 40.0); }

    Exercise exercise(double rate_hz) {
        Exercise exercise;
        exercise.movement = static_cast<Movement>(integer(0, 4));
        exercise.profile = static_cast<MotionProfile>(integer(0, 2));
        if (exercise.profile == MotionProfile::kTrapezoid) {
            exercise.accel_deg_s2 = pick({5.0, 50.0, 500.0, 5000.0, 10000.0});
        }
        exercise.repetitions = integer(1, 2);
        exercise.hold_s = chance(0.5) ? 0.0 : uniform(0.0, 0.4);
        exercise.rest_s = chance(0.5) ? 0.0 : uniform(0.0, 0.4);
        switch (exercise.movement) {
            case Movement::kCircumduction:
                exercise.dorsiflexion_range = {-extent_deg(), extent_deg()};
                exercise.eversion_range = {-extent_deg() / 2.0, extent_deg()};
                exercise.speed_deg_s = speed_deg_s();
                break;
            case Movement::kKeyframes: {
                const int count = integer(2, 5);
                double t_s = 0.0;
                for (int k = 0; k < count; ++k) {
                    sessions::Keyframe keyframe;
                    if (k > 0) {
                        // One tick, a tiny fraction of one, or a comfortable interval.
                        const double interval_s = chance(0.3)   ? 1.0 / rate_hz
                                                  : chance(0.2) ? 1e-6
                                                                : uniform(0.05, 1.0);
                        t_s += interval_s;
                        keyframe.psi_deg = chance(0.3) ? uniform(-5.0, 5.0) : 0.0;
                        keyframe.theta_deg = uniform(-1.0, 1.0) * extent_deg();
                        keyframe.phi_deg = uniform(-0.5, 1.0) * extent_deg();
                    }
                    keyframe.time_s = t_s;
                    exercise.keyframes.push_back(keyframe);
                }
                break;
            }
            default: {
                const double lo = exercise.movement == Movement::kAbduction ? 8.0 : 15.0;
                exercise.from_deg = chance(0.5) ? 0.0 : -uniform(0.05, lo);
                exercise.to_deg = exercise.from_deg + extent_deg();
                exercise.speed_deg_s = speed_deg_s();
                break;
            }
        }
        return exercise;
    }

    std::mt19937 random_;
};

struct Candidate {
    SessionPlan plan;
    kinematics::DeviceProfile profile;
    kinematics::Mechanism mechanism;
    sessions::Trajectory trajectory;
};

/// Feeds every sample to a limiter the way the streamer does (one per tick, run time n / rate); the first
/// refusal, if any.
std::optional<std::string> limiter_refusal(const Candidate& candidate) {
    const kinematics::Mechanism& mechanism = candidate.mechanism;
    SafetyLimiter limiter(
        SafetyLimits{mechanism.stroke_min_m, mechanism.stroke_max_m, *mechanism.max_actuator_speed_m_s},
        mechanism);
    const auto& samples = candidate.trajectory.samples;
    limiter.note_measured(samples.front().lengths_m);
    const double period_s = 1.0 / candidate.trajectory.rate_hz;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const Setpoint setpoint{static_cast<std::uint32_t>(i), static_cast<double>(i) * period_s,
                                samples[i].lengths_m};
        if (auto refusal = limiter.check(setpoint)) {
            return "sample " + std::to_string(i) + ": " + *refusal;
        }
    }
    return std::nullopt;
}

/// The glide to neutral the streamer makes up when a run is stopped at `from` (at rest there), fed to a
/// limiter tick by tick from the plan's sample there; the first refusal, if any.
std::optional<std::string> stop_glide_refusal(const Candidate& candidate,
                                              const sessions::TrajectorySample& from) {
    const kinematics::Mechanism& mechanism = candidate.mechanism;
    const StreamerOptions defaults;
    const double limit_m_s = *mechanism.max_actuator_speed_m_s;
    const Glide glide(mechanism, from.angles_rad, kinematics::Angles::Zero(),
                      defaults.glide_angular_speed_deg_s, limit_m_s * defaults.glide_speed_fraction);
    SafetyLimiter limiter(SafetyLimits{mechanism.stroke_min_m, mechanism.stroke_max_m, limit_m_s}, mechanism);
    limiter.note_measured(from.lengths_m);
    const double period_s = 1.0 / candidate.trajectory.rate_hz;
    for (std::uint32_t tick = 0;; ++tick) {
        const double elapsed_s = tick * period_s;
        if (auto refusal = limiter.check({tick, elapsed_s, glide.at(elapsed_s).lengths_m})) {
            return "stop glide from t=" + std::to_string(from.t_s) + " s: " + *refusal;
        }
        if (elapsed_s >= glide.duration_s()) {
            return std::nullopt;
        }
    }
}

StreamOutcome play(const Candidate& candidate, int index, bool stop_midway, double stop_fraction) {
    auto driver = make_driver("sim", candidate.mechanism, kTimeScale);
    testing::ScratchRun scratch("valid-plays-" + std::to_string(index));
    StreamerOptions options;
    options.time_scale = kTimeScale;
    options.watchdog_bound = std::chrono::milliseconds(400);  // a busy 2-core machine, as the other runs
    // Version 2: a tenth of a second of wall time queued ahead, as a patient's run has (or what the queue
    // holds), not a tenth of a session second, 4 ms of wall time at this scale.
    options.queue_lead_s = 0.1 * kTimeScale;
    Streamer streamer(*driver, candidate.trajectory, scratch.log(), options);
    streamer.start();
    if (stop_midway) {
        const double stop_at_s = stop_fraction * candidate.trajectory.duration_s();
        while (streamer.progress().plan_time_s < stop_at_s && !streamer.finished()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        streamer.stop();
    }
    return streamer.wait();
}

TEST(ValidPlansPlay, ValidPlansAreNeverRefusedByTheLimiter) {
    const unsigned seed = seed_from_environment();
    SCOPED_TRACE("seed " + std::to_string(seed) + " (TALUS_PROPERTY_SEED=" + std::to_string(seed) +
                 " replays this run)");
    PlanGenerator generate(seed);
    const kinematics::DeviceProfile shipped =
        kinematics::parse_device_profile(resources::default_device_profile_json());

    constexpr int kValidWanted = 150;
    constexpr int kPlayEvery = 5;  // one valid plan in five is also played on the simulated device
    int valid = 0;
    int refused_by_validator = 0;
    int refused_by_format = 0;
    int refused_for_speed_between_samples_only = 0;
    int played = 0;
    int stopped = 0;
    int glides_checked = 0;
    for (int attempt = 0; valid < kValidWanted && attempt < 20 * kValidWanted; ++attempt) {
        Candidate candidate;
        candidate.profile = shipped;
        candidate.profile.max_actuator_speed_m_s = generate.speed_limit_m_s();
        candidate.mechanism = kinematics::make_mechanism(candidate.profile);
        try {
            // Through the file format, as a clinician's plan would come.
            candidate.plan = sessions::parse_plan(sessions::plan_to_json(generate.plan()));
        } catch (const sessions::PlanError&) {
            ++refused_by_format;
            continue;
        }
        if (sessions::plan_duration_s(candidate.plan) > kLongestPlan_s) {
            continue;
        }
        try {
            candidate.trajectory =
                sessions::expand_plan(candidate.plan, candidate.mechanism, kinematics::FootSide::kRight);
        } catch (const sessions::PlanError&) {
            ++refused_by_format;  // a trapezoid that cannot meet its keyframe times
            continue;
        }
        const sessions::ValidationReport report = sessions::validate_trajectory(
            candidate.plan, candidate.trajectory, candidate.profile, candidate.mechanism);
        const std::string described = "plan " + sessions::plan_to_json(candidate.plan) + "speed limit " +
                                      std::to_string(*candidate.profile.max_actuator_speed_m_s) + " m/s";
        if (!report.valid()) {
            ++refused_by_validator;
            // Which of the refusals only the sample-to-sample check could see (zero analytic speed).
            bool analytic_speed_ok = true;
            for (const auto& sample : candidate.trajectory.samples) {
                analytic_speed_ok &=
                    sample.leg_speeds_m_s.cwiseAbs().maxCoeff() <= *candidate.profile.max_actuator_speed_m_s;
            }
            refused_for_speed_between_samples_only += analytic_speed_ok && limiter_refusal(candidate);
            continue;
        }
        ++valid;
        const std::optional<std::string> refusal = limiter_refusal(candidate);
        ASSERT_FALSE(refusal) << "valid, but the limiter refuses " << *refusal << "\n" << described;
        // Stopped anywhere in it, the streamer's own glide to neutral passes the limiter too.
        for (int glide = 0; glide < 3; ++glide) {
            const auto& samples = candidate.trajectory.samples;
            const auto& from =
                samples[static_cast<std::size_t>(generate.uniform(0.0, 1.0) * (samples.size() - 1))];
            const std::optional<std::string> glide_refusal = stop_glide_refusal(candidate, from);
            ASSERT_FALSE(glide_refusal) << *glide_refusal << "\n" << described;
            ++glides_checked;
        }
        if (valid % kPlayEvery != 0) {
            continue;
        }
        const bool stop_midway = generate.chance(0.25);
        const StreamOutcome outcome = play(candidate, valid, stop_midway, generate.uniform(0.2, 0.8));
        ++played;
        ASSERT_EQ(outcome.reason.find("safety limiter"), std::string::npos) << outcome.reason << "\n"
                                                                            << described;
        if (stop_midway && outcome.outcome == sessions::RunOutcome::kStopped) {
            ++stopped;
            continue;
        }
        ASSERT_EQ(outcome.outcome, sessions::RunOutcome::kCompleted) << outcome.reason << "\n" << described;
    }
    std::ostringstream counts;
    counts << valid << " valid (" << played << " played, " << stopped << " of them stopped midway), "
           << refused_by_validator << " refused by the validator (" << refused_for_speed_between_samples_only
           << " only for a leg's speed between samples), " << refused_by_format << " refused by the format, "
           << glides_checked << " stop glides checked";
    std::cout << "[ property ] " << counts.str() << "\n";
    EXPECT_EQ(valid, kValidWanted) << counts.str();
    EXPECT_GE(played, kValidWanted / kPlayEvery) << counts.str();
    EXPECT_GE(refused_by_validator, 30) << counts.str();
    EXPECT_GE(refused_for_speed_between_samples_only, 5) << counts.str();
}

}  // namespace
}  // namespace talus::device
