// Jogging through the streamer against the simulated device in this process: a held control moves one axis
// at its capped speed and nothing else, letting go (or not saying it again) holds at once, a refused step is
// held rather than sent, and after an emergency stop a version 3 device is jogged from where it stopped,
// with no reset and no homing move.
#include <thread>

#include <gtest/gtest.h>

#include "support/loopback_host.hpp"
#include "support/plans.hpp"
#include "support/profiles.hpp"
#include "support/scratch_run.hpp"
#include "talus/device/streaming/streamer.hpp"
#include "talus/kinematics/angles.hpp"
#include "talus/sessions/plan_validation.hpp"

namespace talus::device {
namespace {

constexpr double kTimeScale = 4.0;
using Clock = std::chrono::steady_clock;

struct JogLog {
    std::vector<sessions::LoggedSample> samples;
    std::vector<sessions::StoredEvent> events;
    bool has_event(const std::string& containing) const {
        for (const auto& stored : events) {
            if (stored.event.message.find(containing) != std::string::npos) {
                return true;
            }
        }
        return false;
    }
};

JogLog read_back(testing::ScratchRun& scratch) {
    sessions::SessionStore& store = scratch.finish();
    return {store.samples(scratch.run_id()), store.events(scratch.run_id())};
}

class JogTest : public ::testing::Test {
  protected:
    testing::LoopbackHost sim{kTimeScale};
    StreamerOptions options;
    JogSettings settings;

    void SetUp() override {
        options.time_scale = kTimeScale;
        options.watchdog_bound = std::chrono::milliseconds(400);  // a busy 2-core machine
        settings.home_when_needed = true;
    }

    static void wait_for_jogging(Streamer& streamer) {
        const auto until = Clock::now() + std::chrono::seconds(30);
        while (streamer.progress().state != StreamerState::kJogging && !streamer.finished() &&
               Clock::now() < until) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        ASSERT_EQ(streamer.progress().state, StreamerState::kJogging);
    }

    /// Holds `move` for `wall` (said again every 50 ms, as the console's control does), then lets go.
    static void hold(Streamer& streamer, const JogMove& move, std::chrono::milliseconds wall) {
        const auto until = Clock::now() + wall;
        while (Clock::now() < until) {
            ASSERT_TRUE(streamer.jog(move));
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        streamer.end_jog_move();
    }

    static StreamOutcome end(Streamer& streamer) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        streamer.stop();
        return streamer.wait();
    }

    /// A plan run stopped by an emergency stop part way into its first exercise, away from neutral.
    void emergency_stop_a_run() {
        testing::ScratchRun scratch("estop-before-jog");
        const sessions::SessionPlan plan = testing::dorsiflexion_sweep_plan(3, 100.0);
        const sessions::Trajectory expanded =
            sessions::expand_plan(plan, sim.mechanism, kinematics::FootSide::kRight);
        Streamer run(*sim.driver, expanded, scratch.log(), options);
        run.start();
        while (run.progress().plan_time_s < 1.5 && !run.finished()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        run.emergency_stop();
        ASSERT_EQ(run.wait().outcome, sessions::RunOutcome::kEmergencyStop);
        ASSERT_EQ(sim.link->device().state(), DeviceState::kEmergencyStopped);
    }
};

TEST_F(JogTest, AHeldControlMovesOneAngleAtTheCappedSpeedAndLettingGoHolds) {
    testing::ScratchRun scratch("jog-theta");
    Streamer streamer(*sim.driver, settings, scratch.log(), options);
    streamer.start();
    wait_for_jogging(streamer);
    hold(streamer, JogMove{JogMove::Target::kAngle, 1, +1}, std::chrono::milliseconds(500));
    const StreamOutcome outcome = end(streamer);
    ASSERT_EQ(outcome.outcome, sessions::RunOutcome::kCompleted) << outcome.reason;
    const JogLog logged = read_back(scratch);
    ASSERT_GT(logged.samples.size(), 10u);
    const double step_rad = kinematics::radians(settings.angular_speed_deg_s) / settings.rate_hz;
    int moving = 0;
    bool held_after = false;
    for (std::size_t i = 1; i < logged.samples.size(); ++i) {
        const kinematics::Angles change =
            logged.samples[i].commanded.angles_rad - logged.samples[i - 1].commanded.angles_rad;
        EXPECT_NEAR(change[0], 0.0, 1e-9);
        EXPECT_NEAR(change[2], 0.0, 1e-9);
        // Every tick either holds or makes exactly one capped step: never faster, never the other way.
        if (std::abs(change[1]) > 1e-12) {
            EXPECT_NEAR(change[1], step_rad, 1e-9) << "sample " << i;
            EXPECT_FALSE(held_after) << "moved again at sample " << i << " after letting go";
            ++moving;
        } else if (moving > 0) {
            held_after = true;
        }
    }
    EXPECT_GT(moving, 10);
    EXPECT_TRUE(held_after);
    EXPECT_TRUE(logged.has_event("jog theta + from"));
    EXPECT_TRUE(logged.has_event("jog theta + ended at"));
    // The device was told to hold where the jog left it: it does not time out once the host has gone.
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_EQ(sim.link->device().state(), DeviceState::kReady);
    EXPECT_EQ(sim.link->device().fault_bits(), 0u);
}

TEST_F(JogTest, AControlNotSaidAgainStopsAfterTheHoldTimeout) {
    testing::ScratchRun scratch("jog-dead-man");
    settings.hold_timeout = std::chrono::milliseconds(200);
    Streamer streamer(*sim.driver, settings, scratch.log(), options);
    streamer.start();
    wait_for_jogging(streamer);
    ASSERT_TRUE(streamer.jog(JogMove{JogMove::Target::kAngle, 2, -1}));  // said once, never again
    std::this_thread::sleep_for(std::chrono::milliseconds(800));
    EXPECT_FALSE(streamer.progress().jog_move);
    const StreamOutcome outcome = end(streamer);
    ASSERT_EQ(outcome.outcome, sessions::RunOutcome::kCompleted) << outcome.reason;
    const JogLog logged = read_back(scratch);
    const double moved_rad =
        logged.samples.front().commanded.angles_rad[2] - logged.samples.back().commanded.angles_rad[2];
    const double step_rad = kinematics::radians(settings.angular_speed_deg_s) / settings.rate_hz;
    // At most the ticks the hold timeout lasts (wall time, time-scaled), and the tick that noticed.
    const double most_ticks = 0.2 * kTimeScale * settings.rate_hz + 2.0;
    EXPECT_GT(moved_rad, 0.0);
    EXPECT_LE(moved_rad, most_ticks * step_rad + 1e-9);
    EXPECT_TRUE(logged.has_event("not held again within 200 ms"));
}

TEST_F(JogTest, AStepTheCallerRefusesIsHeldNotSent) {
    testing::ScratchRun scratch("jog-refused");
    const double bound_rad = kinematics::radians(1.0);
    settings.angular_speed_deg_s = kMaxJogAngularSpeed_deg_s;
    settings.check_step = [bound_rad](const kinematics::Angles&,
                                      const kinematics::Angles& to_rad) -> std::optional<std::string> {
        if (to_rad[1] > bound_rad) {
            return "beyond the test's 1 degree";
        }
        return std::nullopt;
    };
    Streamer streamer(*sim.driver, settings, scratch.log(), options);
    streamer.start();
    wait_for_jogging(streamer);
    hold(streamer, JogMove{JogMove::Target::kAngle, 1, +1}, std::chrono::milliseconds(600));
    const StreamOutcome outcome = end(streamer);
    ASSERT_EQ(outcome.outcome, sessions::RunOutcome::kCompleted) << outcome.reason;
    const JogLog logged = read_back(scratch);
    double highest_rad = -1.0;
    for (const auto& sample : logged.samples) {
        highest_rad = std::max(highest_rad, sample.commanded.angles_rad[1]);
    }
    const double step_rad = kinematics::radians(settings.angular_speed_deg_s) / settings.rate_hz;
    EXPECT_LE(highest_rad, bound_rad);
    EXPECT_GT(highest_rad, bound_rad - step_rad - 1e-9);
    EXPECT_TRUE(logged.has_event("held at"));
    EXPECT_TRUE(logged.has_event("beyond the test's 1 degree"));
}

TEST_F(JogTest, TheLimiterStopsAJogAtTheMechanismsEdgeWithoutAFault) {
    testing::ScratchRun scratch("jog-edge");
    settings.leg_speed_m_s = kMaxJogLegSpeed_m_s;
    Streamer streamer(*sim.driver, settings, scratch.log(), options);
    streamer.start();
    wait_for_jogging(streamer);
    // One actuator shortened for far longer than the stroke (or the joints) allow: the jog stops at the edge.
    const double stroke_min_m = sim.driver->limits().stroke_min_m;
    const auto until = Clock::now() + std::chrono::seconds(20);
    while (!streamer.progress().jog_held_because && Clock::now() < until && !streamer.finished()) {
        ASSERT_TRUE(streamer.jog(JogMove{JogMove::Target::kLeg, 0, -1}));
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ASSERT_TRUE(streamer.progress().jog_held_because) << "never reached an edge";
    const std::string why = *streamer.progress().jog_held_because;
    streamer.end_jog_move();
    const StreamOutcome outcome = end(streamer);
    ASSERT_EQ(outcome.outcome, sessions::RunOutcome::kCompleted) << outcome.reason;
    const JogLog logged = read_back(scratch);
    for (const auto& sample : logged.samples) {
        ASSERT_GE(sample.commanded.lengths_m[0], stroke_min_m);
        EXPECT_NEAR(sample.commanded.lengths_m[1], logged.samples.front().commanded.lengths_m[1], 1e-12);
        EXPECT_NEAR(sample.commanded.lengths_m[2], logged.samples.front().commanded.lengths_m[2], 1e-12);
    }
    EXPECT_TRUE(logged.has_event(why));
}

TEST_F(JogTest, AfterAnEmergencyStopAVersion3DeviceJogsFromWhereItStoppedWithoutHoming) {
    emergency_stop_a_run();
    const kinematics::LegLengths stopped_m = sim.link->device().actuators().positions_m();
    testing::ScratchRun scratch("jog-after-estop");
    settings.home_when_needed = false;  // the foot is strapped: no homing move
    Streamer streamer(*sim.driver, settings, scratch.log(), options);
    streamer.start();
    wait_for_jogging(streamer);
    hold(streamer, JogMove{JogMove::Target::kAngle, 1, -1}, std::chrono::milliseconds(300));
    const StreamOutcome outcome = end(streamer);
    ASSERT_EQ(outcome.outcome, sessions::RunOutcome::kCompleted) << outcome.reason;
    const JogLog logged = read_back(scratch);
    ASSERT_FALSE(logged.samples.empty());
    EXPECT_LT((logged.samples.front().commanded.lengths_m - stopped_m).cwiseAbs().maxCoeff(), 1e-5);
    EXPECT_TRUE(logged.has_event("told to hold where the legs are"));
    EXPECT_FALSE(logged.has_event("homing"));
    EXPECT_FALSE(logged.has_event("homed"));
}

TEST_F(JogTest, AfterAnEmergencyStopAVersion2DeviceIsNotJoggedWithoutHoming) {
    testing::LoopbackHost v2(kTimeScale, [](SimulatedDeviceConfig& config) { config.protocol_version = 2; });
    sim = std::move(v2);
    emergency_stop_a_run();
    testing::ScratchRun scratch("jog-v2");
    settings.home_when_needed = false;
    Streamer streamer(*sim.driver, settings, scratch.log(), options);
    streamer.start();
    const StreamOutcome outcome = streamer.wait();
    EXPECT_EQ(outcome.outcome, sessions::RunOutcome::kStopped);
    EXPECT_NE(outcome.reason.find("cannot release an emergency stop in place"), std::string::npos)
        << outcome.reason;
    EXPECT_EQ(outcome.progress.setpoints_sent, 0);
    EXPECT_EQ(sim.link->device().state(), DeviceState::kEmergencyStopped);
}

TEST_F(JogTest, RefusesSpeedsAboveItsCapsAndInvalidMoves) {
    testing::ScratchRun scratch("jog-too-fast");
    settings.angular_speed_deg_s = kMaxJogAngularSpeed_deg_s * 2.0;
    Streamer streamer(*sim.driver, settings, scratch.log(), options);
    EXPECT_FALSE(streamer.jog(JogMove{JogMove::Target::kAngle, 3, +1}));
    EXPECT_FALSE(streamer.jog(JogMove{JogMove::Target::kLeg, 0, 0}));
    streamer.start();
    const StreamOutcome outcome = streamer.wait();
    EXPECT_EQ(outcome.outcome, sessions::RunOutcome::kStopped);
    EXPECT_NE(outcome.reason.find("jog speed 20 deg/s"), std::string::npos) << outcome.reason;
    EXPECT_EQ(outcome.progress.setpoints_sent, 0);
}

TEST(JogMoves, APlanStreamerTakesNoJogControl) {
    testing::LoopbackHost sim{1.0};
    testing::ScratchRun scratch("plan-no-jog");
    const sessions::SessionPlan plan = testing::dorsiflexion_sweep_plan(1, 100.0);
    Streamer streamer(*sim.driver, sessions::expand_plan(plan, sim.mechanism, kinematics::FootSide::kRight),
                      scratch.log());
    EXPECT_FALSE(streamer.jog(JogMove{}));
}

}  // namespace
}  // namespace talus::device
