// The run service on the simulated device, time-scaled: a plan is validated for the patient before anything
// moves, its run is logged whatever ends it, the streamer's glides keep to the plan's transition speed, and
// a homed device stays homed for the next run on the same setup; an emergency stop or a fault latches until
// acknowledged, and the device's last report is fresh only while it reports.
#include "talus/clinic/run_service.hpp"

#include <sqlite3.h>

#include <QElapsedTimer>
#include <QProcess>
#include <QSignalSpy>
#include <gtest/gtest.h>

#include "support/checklists.hpp"
#include "support/clinic_scratch.hpp"
#include "support/plans.hpp"

namespace talus::clinic {
namespace {

using sessions::RunOutcome;
using testing::kRunTimeoutMs;

/// talus-devsim on a pseudo-terminal, with a fault scheduled: a real device's faults, in real time.
class FaultyDevsim {
  public:
    explicit FaultyDevsim(const QString& fault = {}) {
        process_.setProgram(QStringLiteral(TALUS_DEVSIM_PATH));
        if (!fault.isEmpty()) {
            process_.setArguments({QStringLiteral("--fault"), fault});
        }
        process_.start();
        if (process_.waitForStarted() && process_.waitForReadyRead(10'000)) {
            pty_ = QString::fromUtf8(process_.readLine()).trimmed();
        }
    }
    ~FaultyDevsim() {
        process_.terminate();
        if (!process_.waitForFinished(5'000)) {
            process_.kill();
            process_.waitForFinished();
        }
    }
    /// Injects a fault now, as typed on its stdin ("stall:2").
    void inject(const QString& fault) {
        process_.write((fault + QLatin1Char('\n')).toUtf8());
        process_.waitForBytesWritten(5'000);
    }
    /// "serial:/dev/pts/N"; empty when talus-devsim did not start.
    QString device() const { return pty_.isEmpty() ? QString() : QStringLiteral("serial:") + pty_; }

  private:
    QProcess process_;
    QString pty_;
};

class RunServiceTest : public ::testing::Test {
  protected:
    testing::ScratchClinic clinic;
    RunService runs;
    std::optional<RunEnding> ending;

    RunServiceTest() {
        QObject::connect(&runs, &RunService::finished, [this](const RunEnding& ended) { ending = ended; });
    }

    RunRequest request_for(const sessions::SessionPlan& plan) const {
        return {clinic.patient(),
                plan,
                std::nullopt,
                testing::simulated_device(),
                kinematics::FootSide::kRight,
                testing::complete_checklist()};
    }
    /// Starts the plan, failing the test when the service refuses.
    void start(const sessions::SessionPlan& plan) {
        const std::optional<RunRefusal> refused = runs.start(clinic.store(), request_for(plan));
        ASSERT_FALSE(refused) << refused->message.toStdString();
        ASSERT_TRUE(runs.running());
    }
    bool wait_for_ending() {
        return testing::wait_until([this] { return ending.has_value(); });
    }
    /// Until the plan plays with the platform at least `theta_deg` dorsiflexed.
    bool wait_until_playing_at(double theta_deg) {
        return testing::wait_until([this, theta_deg] {
            const std::optional<device::StreamProgress> progress = runs.progress();
            return progress && progress->state == device::StreamerState::kPlaying && progress->commanded &&
                   progress->commanded->angles_rad.y() * 180.0 / std::numbers::pi >= theta_deg;
        });
    }
};

TEST_F(RunServiceTest, PlaysAPlanToCompletionAndLogsEverySetpoint) {
    start(testing::gentle_plan(1));
    ASSERT_TRUE(wait_for_ending());
    EXPECT_EQ(ending->outcome, RunOutcome::kCompleted);
    EXPECT_FALSE(ending->log_problem);
    EXPECT_GT(ending->samples_kept, 100);
    EXPECT_EQ(ending->samples_kept, ending->progress.setpoints_sent);
    const auto stored = clinic.store().runs(clinic.patient().id);
    ASSERT_EQ(stored.size(), 1u);
    EXPECT_EQ(stored.front().id, ending->run_id);
    EXPECT_EQ(stored.front().outcome, RunOutcome::kCompleted);
    EXPECT_EQ(stored.front().sample_count, ending->samples_kept);
    EXPECT_EQ(stored.front().device, "sim");
    ASSERT_TRUE(runs.latest_run());
    EXPECT_EQ(runs.latest_run()->run_id, ending->run_id);
    EXPECT_EQ(runs.latest_run()->plan.patient_code.value_or(""), clinic.patient().code);
    EXPECT_FALSE(runs.device_active());
}

TEST_F(RunServiceTest, TheGlideBackToNeutralAfterAStopKeepsToThePlansTransitionSpeed) {
    // 5 deg/s, half the streamer's own default: a glide at 10 deg/s would be the default, not the plan.
    start(testing::plan_away_from_neutral(5.0, 20));
    ASSERT_TRUE(wait_until_playing_at(10.0));
    runs.stop();
    ASSERT_TRUE(wait_for_ending());
    EXPECT_EQ(ending->outcome, RunOutcome::kStopped);
    const std::optional<double> peak = testing::stop_glide_peak_speed_deg_s(clinic.store(), ending->run_id);
    ASSERT_TRUE(peak) << "no glide to neutral in the log";
    EXPECT_LE(*peak, 5.0 * 1.01);
    EXPECT_GT(*peak, 4.0);  // the plan's speed, not something slower that would hide the default
}

TEST_F(RunServiceTest, AnInvalidPlanNeverMovesAndNothingIsRecorded) {
    sessions::SessionPlan plan = testing::gentle_plan(1);
    plan.exercises[0].to_deg = 70.0;  // beyond the clinical range and the stroke
    const std::optional<RunRefusal> refused = runs.start(clinic.store(), request_for(plan));
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->reason, RunRefusal::Reason::kPlanInvalid);
    EXPECT_FALSE(refused->report.valid());
    EXPECT_TRUE(refused->message.contains(QStringLiteral("not valid"))) << refused->message.toStdString();
    EXPECT_FALSE(runs.device_active());
    EXPECT_TRUE(clinic.store().runs(clinic.patient().id).empty());
}

TEST_F(RunServiceTest, ThePatientsPainFreeRangeNarrowsWhatThePlanMayDo) {
    kinematics::RangeOfMotion guarded = kinematics::paper_clinical_range();
    guarded.dorsiflexion = {-3.0, 3.0};
    clinic.store().add_assessment(clinic.patient().id, guarded, "guarded");
    const std::optional<RunRefusal> refused =
        runs.start(clinic.store(), request_for(testing::gentle_plan(1)));
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->reason, RunRefusal::Reason::kPlanInvalid);
    EXPECT_TRUE(clinic.store().runs(clinic.patient().id).empty());
}

TEST_F(RunServiceTest, ADeviceChoiceThatMakesNoDriverIsRefusedInTheDeviceLayersWords) {
    RunRequest request = request_for(testing::gentle_plan(1));
    request.device.device = QStringLiteral("usb");
    const std::optional<RunRefusal> refused = runs.start(clinic.store(), request);
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->reason, RunRefusal::Reason::kDeviceUnusable);
    EXPECT_NE(refused->detail.find("usb"), std::string::npos) << refused->detail;
    EXPECT_FALSE(runs.use_device(request.device).isEmpty());
    EXPECT_TRUE(clinic.store().runs(clinic.patient().id).empty());
}

TEST_F(RunServiceTest, ASecondStartWhileARunPlaysIsRefused) {
    start(testing::gentle_plan(20));
    const std::optional<RunRefusal> refused =
        runs.start(clinic.store(), request_for(testing::gentle_plan(1)));
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->reason, RunRefusal::Reason::kDeviceBusy);
    EXPECT_FALSE(runs.home(testing::simulated_device()).isEmpty());
    runs.emergency_stop();
    ASSERT_TRUE(wait_for_ending());
    EXPECT_EQ(ending->outcome, RunOutcome::kEmergencyStop);
    EXPECT_EQ(clinic.store().runs(clinic.patient().id).size(), 1u);
}

TEST_F(RunServiceTest, PauseResumeAndStopAreLoggedAndTheRunEndsStopped) {
    start(testing::gentle_plan(20));
    ASSERT_TRUE(wait_until_playing_at(-90.0));
    runs.pause();
    ASSERT_TRUE(testing::wait_until([this] { return runs.state() == device::StreamerState::kPaused; }));
    runs.resume();
    ASSERT_TRUE(testing::wait_until([this] { return runs.state() == device::StreamerState::kPlaying; }));
    runs.stop();
    ASSERT_TRUE(wait_for_ending());
    EXPECT_EQ(ending->outcome, RunOutcome::kStopped);
    bool paused = false;
    bool resumed = false;
    for (const sessions::StoredEvent& stored : clinic.store().events(ending->run_id)) {
        paused = paused || stored.event.kind == sessions::EventKind::kPause;
        resumed = resumed || stored.event.kind == sessions::EventKind::kResume;
    }
    EXPECT_TRUE(paused);
    EXPECT_TRUE(resumed);
}

TEST_F(RunServiceTest, TheSpeedOverrideStartsWhereAskedChangesLiveAndIsLogged) {
    RunRequest request = request_for(testing::gentle_plan(20));
    request.speed_percent = 20;
    const std::optional<RunRefusal> refused = runs.start(clinic.store(), request);
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->reason, RunRefusal::Reason::kSpeedOutOfRange);
    EXPECT_TRUE(clinic.store().runs(clinic.patient().id).empty()) << "a refused start recorded a run";
    EXPECT_FALSE(runs.set_speed(50).isEmpty()) << "no run is playing: nothing to change";

    request.speed_percent = 60;
    ASSERT_FALSE(runs.start(clinic.store(), request));
    ASSERT_TRUE(wait_until_playing_at(-90.0));
    EXPECT_DOUBLE_EQ(runs.progress()->speed_fraction, 0.6);
    EXPECT_FALSE(runs.set_speed(101).isEmpty());
    EXPECT_FALSE(runs.set_speed(24).isEmpty());
    EXPECT_EQ(runs.speed_percent(), 60);
    EXPECT_TRUE(runs.set_speed(35).isEmpty());
    EXPECT_EQ(runs.speed_percent(), 35);
    ASSERT_TRUE(testing::wait_until([this] { return runs.progress()->speed_fraction == 0.35; }));
    runs.stop();
    ASSERT_TRUE(wait_for_ending());
    std::vector<std::string> changes;
    for (const sessions::StoredEvent& stored : clinic.store().events(ending->run_id)) {
        if (stored.event.kind == sessions::EventKind::kSpeed) {
            changes.push_back(stored.event.message);
        }
    }
    ASSERT_EQ(changes.size(), 2u);
    EXPECT_NE(changes[0].find("60 % of the plan's from the start"), std::string::npos) << changes[0];
    EXPECT_NE(changes[1].find("35 % of the plan's (was 60 %)"), std::string::npos) << changes[1];
}

TEST_F(RunServiceTest, ARunLeftPlayingWhenTheServiceGoesIsHaltedAndItsLogKept) {
    std::int64_t run_id = 0;
    {
        RunService closing;
        const std::optional<RunRefusal> refused =
            closing.start(clinic.store(), request_for(testing::gentle_plan(20)));
        ASSERT_FALSE(refused) << refused->message.toStdString();
        run_id = closing.latest_run()->run_id;
        ASSERT_TRUE(testing::wait_until([&closing] {
            const auto progress = closing.progress();
            return progress && progress->setpoints_sent > 50;
        }));
    }
    const auto stored = clinic.store().runs(clinic.patient().id);
    ASSERT_EQ(stored.size(), 1u);
    EXPECT_EQ(stored.front().id, run_id);
    EXPECT_EQ(stored.front().outcome, RunOutcome::kEmergencyStop);
    EXPECT_GT(stored.front().sample_count, 50);
    EXPECT_EQ(clinic.store().integrity_check(), "ok");
}

TEST_F(RunServiceTest, HomesOnItsOwnAndTheNextRunKeepsThatHome) {
    QSignalSpy homed(&runs, &RunService::homed);
    ASSERT_EQ(runs.home(testing::simulated_device()), QString());
    EXPECT_TRUE(runs.homing());
    EXPECT_TRUE(runs.device_active());
    ASSERT_TRUE(testing::wait_until([&homed] { return !homed.isEmpty(); }, 30'000));
    EXPECT_FALSE(runs.device_active());
    start(testing::gentle_plan(1));
    ASSERT_TRUE(wait_for_ending());
    EXPECT_EQ(ending->outcome, RunOutcome::kCompleted);
    EXPECT_TRUE(testing::run_found_the_device_homed(clinic.store(), ending->run_id));
    EXPECT_FALSE(testing::run_homed_the_device(clinic.store(), ending->run_id));
}

TEST_F(RunServiceTest, AHomeMadeForAnotherSetupIsNotKept) {
    QSignalSpy homed(&runs, &RunService::homed);
    DeviceSetup slower = testing::simulated_device();
    slower.time_scale = 2.0;
    ASSERT_EQ(runs.home(slower), QString());
    ASSERT_TRUE(testing::wait_until([&homed] { return !homed.isEmpty(); }, 30'000));
    start(testing::gentle_plan(1));  // at kTimeScale: another driver, a device that was never homed
    ASSERT_TRUE(wait_for_ending());
    EXPECT_EQ(ending->outcome, RunOutcome::kCompleted);
    EXPECT_TRUE(testing::run_homed_the_device(clinic.store(), ending->run_id));
}

TEST_F(RunServiceTest, AnEmergencyStopDuringHomingEndsIt) {
    QSignalSpy failed(&runs, &RunService::home_failed);
    ASSERT_EQ(runs.home(testing::simulated_device()), QString());
    runs.emergency_stop();
    EXPECT_FALSE(runs.device_active());
    ASSERT_EQ(failed.count(), 1);
    EXPECT_TRUE(failed.at(0).at(0).toString().contains(QStringLiteral("emergency stop")));
    ASSERT_TRUE(runs.latch());
    EXPECT_EQ(runs.latch()->cause, StopLatch::Cause::kEmergencyStop);
    EXPECT_TRUE(runs.latch()->during_homing);
    EXPECT_FALSE(runs.latch()->run_id);
    EXPECT_TRUE(runs.home(testing::simulated_device()).contains(QStringLiteral("Acknowledge")));
}

TEST_F(RunServiceTest, AnEmergencyStopLatchesAndHomeAndStartWaitForTheAcknowledge) {
    QSignalSpy latch_changes(&runs, &RunService::latch_changed);
    start(testing::gentle_plan(20));
    ASSERT_TRUE(testing::wait_until([this] {
        const std::optional<device::StreamProgress> progress = runs.progress();
        return progress && progress->state == device::StreamerState::kPlaying && progress->plan_time_s > 0.3;
    }));
    runs.emergency_stop();
    ASSERT_TRUE(wait_for_ending());
    ASSERT_EQ(ending->outcome, RunOutcome::kEmergencyStop);
    ASSERT_TRUE(runs.awaiting_acknowledge());
    EXPECT_EQ(latch_changes.count(), 1);
    EXPECT_EQ(runs.latch()->cause, StopLatch::Cause::kEmergencyStop);
    EXPECT_EQ(runs.latch()->run_id, ending->run_id);
    EXPECT_FALSE(runs.latch()->during_homing);
    EXPECT_GT(runs.latch()->plan_time_s, 0.0);

    const std::optional<RunRefusal> refused =
        runs.start(clinic.store(), request_for(testing::gentle_plan(1)));
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->reason, RunRefusal::Reason::kAwaitingAcknowledge);
    EXPECT_TRUE(refused->message.contains(QStringLiteral("emergency stop")))
        << refused->message.toStdString();
    EXPECT_TRUE(refused->message.contains(QStringLiteral("Check the patient")))
        << refused->message.toStdString();
    const QString home_refused = runs.home(testing::simulated_device());
    EXPECT_TRUE(home_refused.contains(QStringLiteral("Acknowledge"))) << home_refused.toStdString();
    EXPECT_FALSE(runs.device_active());
    EXPECT_EQ(clinic.store().runs(clinic.patient().id).size(), 1u);  // nothing recorded by the refusals

    runs.acknowledge();
    EXPECT_FALSE(runs.awaiting_acknowledge());
    EXPECT_EQ(latch_changes.count(), 2);
    ending.reset();
    start(testing::gentle_plan(1));
    ASSERT_TRUE(wait_for_ending());
    EXPECT_EQ(ending->outcome, RunOutcome::kCompleted);
    EXPECT_FALSE(runs.awaiting_acknowledge());  // a completed run latches nothing
}

TEST_F(RunServiceTest, AStalledActuatorLatchesAFaultThatStartDoesNotClear) {
    const FaultyDevsim devsim(QStringLiteral("stall:2@0.3"));
    ASSERT_FALSE(devsim.device().isEmpty()) << "talus-devsim did not start";
    RunRequest request = request_for(testing::gentle_plan(5));
    request.device.device = devsim.device();
    request.device.time_scale = 1.0;  // a device on a serial line moves in real time
    const std::optional<RunRefusal> refused = runs.start(clinic.store(), request);
    ASSERT_FALSE(refused) << refused->message.toStdString();
    ASSERT_TRUE(wait_for_ending());
    ASSERT_EQ(ending->outcome, RunOutcome::kDeviceFault) << ending->reason;
    ASSERT_TRUE(runs.latch());
    EXPECT_EQ(runs.latch()->cause, StopLatch::Cause::kDeviceFault);
    EXPECT_EQ(runs.latch()->reason, ending->reason);
    EXPECT_FALSE(runs.latch()->reason.empty());

    // One click on Start used to reset the stalled device, home it and run again.
    const std::optional<RunRefusal> again = runs.start(clinic.store(), request);
    ASSERT_TRUE(again);
    EXPECT_EQ(again->reason, RunRefusal::Reason::kAwaitingAcknowledge);
    EXPECT_TRUE(again->message.contains(QStringLiteral("device fault"))) << again->message.toStdString();
    EXPECT_FALSE(runs.home(request.device).isEmpty());
    EXPECT_FALSE(runs.device_active());
    EXPECT_EQ(clinic.store().runs(clinic.patient().id).size(), 1u);
}

TEST_F(RunServiceTest, AnEmergencyStopTheDeviceDoesNotConfirmLatchesSayingUseTheHardwareStop) {
    // Issue 23.1: the run's ending and the latch no longer say the platform was halted.
    const FaultyDevsim devsim(QStringLiteral("ignore-stop@0"));
    ASSERT_FALSE(devsim.device().isEmpty()) << "talus-devsim did not start";
    RunRequest request = request_for(testing::gentle_plan(5));
    request.device.device = devsim.device();
    request.device.time_scale = 1.0;
    const std::optional<RunRefusal> refused = runs.start(clinic.store(), request);
    ASSERT_FALSE(refused) << refused->message.toStdString();
    ASSERT_TRUE(testing::wait_until([this] { return runs.progress() && runs.progress()->plan_time_s > 0.3; },
                                    kRunTimeoutMs));
    runs.emergency_stop();
    ASSERT_TRUE(wait_for_ending());
    EXPECT_EQ(ending->outcome, RunOutcome::kDeviceFault) << ending->reason;
    EXPECT_TRUE(ending->halt_unconfirmed()) << ending->reason;
    ASSERT_TRUE(runs.latch());
    EXPECT_TRUE(runs.latch()->halt_unconfirmed);
    EXPECT_EQ(runs.latch()->cause, StopLatch::Cause::kDeviceFault);
    const std::optional<RunRefusal> again = runs.start(clinic.store(), request);
    ASSERT_TRUE(again);
    EXPECT_TRUE(again->message.contains(QStringLiteral("hardware emergency stop")))
        << again->message.toStdString();
}

TEST_F(RunServiceTest, AHomingMoveStoppedOnADeviceThatDoesNotConfirmItLatchesSayingUseTheHardwareStop) {
    FaultyDevsim devsim;
    ASSERT_FALSE(devsim.device().isEmpty()) << "talus-devsim did not start";
    devsim.inject(QStringLiteral("ignore-stop"));
    DeviceSetup setup = testing::simulated_device();
    setup.device = devsim.device();
    setup.time_scale = 1.0;
    QSignalSpy failed(&runs, &RunService::home_failed);
    ASSERT_EQ(runs.home(setup), QString());
    ASSERT_TRUE(testing::wait_until([this] { return runs.homing_legs().has_value(); }, 5'000));
    runs.emergency_stop();
    ASSERT_EQ(failed.count(), 1);
    const QString why = failed.at(0).at(0).toString();
    EXPECT_TRUE(why.contains(QStringLiteral("did not confirm that it stopped"))) << why.toStdString();
    ASSERT_TRUE(runs.latch());
    EXPECT_TRUE(runs.latch()->halt_unconfirmed);
    EXPECT_EQ(runs.latch()->cause, StopLatch::Cause::kDeviceFault);
}

TEST_F(RunServiceTest, AHomingMoveThatStallsSaysWhichActuatorAndHowFarShortWithinSeconds) {
    FaultyDevsim devsim;
    ASSERT_FALSE(devsim.device().isEmpty()) << "talus-devsim did not start";
    devsim.inject(QStringLiteral("stall:2"));  // actuator 2 does not move from power-on
    DeviceSetup setup = testing::simulated_device();
    setup.device = devsim.device();
    setup.time_scale = 1.0;
    QSignalSpy failed(&runs, &RunService::home_failed);
    ASSERT_EQ(runs.home(setup), QString());
    // Each leg's way home is there to see while it homes.
    ASSERT_TRUE(testing::wait_until([this] { return runs.homing_legs().has_value(); }, 5'000));
    const QElapsedTimer since_start = [] {
        QElapsedTimer timer;
        timer.start();
        return timer;
    }();
    ASSERT_TRUE(testing::wait_until([&failed] { return !failed.isEmpty(); }, 30'000));
    // Well before the minute the old homing waited for nothing.
    EXPECT_LT(since_start.elapsed(), 20'000);
    const QString why = failed.at(0).at(0).toString();
    EXPECT_TRUE(why.contains(QStringLiteral("no actuator has moved"))) << why.toStdString();
    EXPECT_TRUE(why.contains(QStringLiteral("actuator 2 is 4.0 mm short of its home position")))
        << why.toStdString();
    EXPECT_FALSE(why.contains(QStringLiteral("actuator 1"))) << why.toStdString();
    ASSERT_TRUE(runs.latch());
    EXPECT_EQ(runs.latch()->cause, StopLatch::Cause::kDeviceFault);
    EXPECT_TRUE(runs.latch()->during_homing);
}

TEST_F(RunServiceTest, TheRequestsNotesAreTheRunsFirstEvents) {
    const std::vector<sessions::RunEvent> notes{
        {0.0,
         sessions::EventKind::kNote,
         "device profile changed to loose; looser: actuator speed 0.05 -> 5 m/s",
         "profile_loosened",
         {{"from", "default"}, {"to", "loose"}, {"looser", "1"}}}};
    ASSERT_FALSE(runs.start(clinic.store(), request_for(testing::gentle_plan(1)), notes));
    ASSERT_TRUE(wait_for_ending());
    const auto events = clinic.store().events(ending->run_id);
    ASSERT_FALSE(events.empty());
    EXPECT_EQ(events.front().event, notes.front());  // its code and args too
}

TEST_F(RunServiceTest, ALogTheDatabaseRefusesIsSaidWaitingStopsTheRunAndArrivesWhenItIsTakenAgain) {
    EXPECT_FALSE(runs.log_backlog());  // no run logs
    // Long enough (80 s of plan, 20 s at kTimeScale) that the run is still playing when the log's commits
    // give up waiting for the lock (the run log's lock deadline, 1 s): with 20 repetitions it could end
    // first on a loaded machine.
    start(testing::plan_away_from_neutral(10.0, 80));
    ASSERT_TRUE(wait_until_playing_at(5.0));
    ASSERT_TRUE(runs.log_backlog());
    EXPECT_FALSE(runs.log_backlog()->worth_showing());  // a few rows between two commits
    // Another program holds the database's write lock: the log's commits fail once they give up waiting.
    sqlite3* other = nullptr;
    ASSERT_EQ(sqlite3_open(clinic.database_path().toStdString().c_str(), &other), SQLITE_OK);
    // The log's own commit may hold the lock at this instant: wait for it, as any program would.
    sqlite3_busy_timeout(other, 5000);
    ASSERT_EQ(sqlite3_exec(other, "BEGIN EXCLUSIVE", nullptr, nullptr, nullptr), SQLITE_OK);
    ASSERT_TRUE(testing::wait_until([this] {
        const std::optional<LogBacklog> backlog = runs.log_backlog();
        return backlog && backlog->problem;
    }));
    const LogBacklog refused = *runs.log_backlog();
    EXPECT_GT(refused.rows_waiting, 0);
    EXPECT_TRUE(refused.worth_showing());
    // The run stops safely on its own; the lock goes before it is closed, and everything arrives.
    ASSERT_EQ(sqlite3_exec(other, "COMMIT", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(other);
    ASSERT_TRUE(wait_for_ending());
    EXPECT_EQ(ending->outcome, RunOutcome::kStopped);
    EXPECT_NE(ending->reason.find("run log cannot be written"), std::string::npos) << ending->reason;
    EXPECT_EQ(ending->samples_kept, ending->progress.setpoints_sent);
    EXPECT_EQ(clinic.store().sample_count(ending->run_id), ending->progress.setpoints_sent);
    EXPECT_FALSE(runs.log_backlog());
}

TEST_F(RunServiceTest, TheMeasuredPoseIsFreshWhileARunPlaysAndStaleOnceItEnds) {
    EXPECT_EQ(runs.measured_pose().freshness, Freshness::kUnknown);
    start(testing::plan_away_from_neutral(10.0, 20));
    ASSERT_TRUE(wait_until_playing_at(10.0));
    ASSERT_TRUE(testing::wait_until([this] { return runs.measured_pose().fresh(); }, 5'000));
    runs.emergency_stop();
    ASSERT_TRUE(wait_for_ending());
    const MeasuredPose halted = runs.measured_pose();
    EXPECT_EQ(halted.freshness, Freshness::kStale);  // the device no longer reports: not "measured" now
    ASSERT_TRUE(halted.angles_rad);
    EXPECT_GT(halted.angles_rad->y() * 180.0 / std::numbers::pi, 5.0);  // where it halted, dorsiflexed

    // Homed: the halted pose says nothing any more; the homing move's own reports say where it went.
    runs.acknowledge();
    QSignalSpy homed(&runs, &RunService::homed);
    ASSERT_EQ(runs.home(testing::simulated_device()), QString());
    ASSERT_TRUE(testing::wait_until([&homed] { return !homed.isEmpty(); }, 30'000));
    const MeasuredPose at_home = runs.measured_pose();
    EXPECT_EQ(at_home.freshness, Freshness::kStale);  // disconnected after homing: reported, not reporting
    ASSERT_TRUE(at_home.angles_rad);
    EXPECT_LT(at_home.angles_rad->cwiseAbs().maxCoeff() * 180.0 / std::numbers::pi, 0.5);  // neutral
}

}  // namespace
}  // namespace talus::clinic
