#include "talus/ui/run_session.hpp"

#include <exception>

#include <QDateTime>

#include "talus/device/device_choice.hpp"
#include "talus/kinematics/device_profile_json.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/ui/exercise_wording.hpp"
#include "talus/ui/run_wording.hpp"

namespace talus::ui {

namespace {

constexpr int kHomingPollMs = 20;
constexpr double kHomingTimeoutS = 60.0;

QString text_of(const std::exception& error) {
    return QString::fromStdString(error.what());
}

double wall_seconds() {
    return QDateTime::currentMSecsSinceEpoch() / 1000.0;
}

}  // namespace

RunSession::RunSession(QObject* parent) : QObject(parent) {
    qRegisterMetaType<talus::device::StreamerState>();
    homing_timer_.setInterval(kHomingPollMs);
    connect(&homing_timer_, &QTimer::timeout, this, &RunSession::poll_homing);
}

RunSession::~RunSession() {
    if (streamer_) {
        streamer_->emergency_stop();
        const device::StreamOutcome outcome = streamer_->wait();
        streamer_.reset();
        recorder_->finish(outcome.outcome);  // its queued on_finished will never run now
    }
    if (homing()) {
        driver_->emergency_stop();
    }
}

QString RunSession::start(const RunSetup& setup) {
    if (device_active()) {
        return tr("The device is busy: wait for it or press the emergency stop.");
    }
    if (setup.store == nullptr) {
        return tr("No database is open: the run could not be logged, so it does not start.");
    }
    const kinematics::Mechanism mechanism = kinematics::make_mechanism(setup.profile);
    sessions::Trajectory trajectory;
    try {
        trajectory = sessions::expand_plan(setup.plan, mechanism);
        const sessions::ValidationReport report =
            sessions::validate_trajectory(setup.plan, trajectory, setup.profile, mechanism, setup.validation);
        if (!report.valid()) {
            return tr("The plan is not valid for this patient and device (%n invalid stretch(es), the first: "
                      "%1). "
                      "Fix it in the composer; nothing moved.",
                      "", static_cast<int>(report.violations.size()))
                .arg(QString::fromStdString(report.violations.front().message));
        }
    } catch (const std::exception& error) {
        return tr("The plan cannot be played: %1").arg(text_of(error));
    }
    std::unique_ptr<device::Driver> driver;
    try {
        driver = driver_for(setup.device, setup.profile, setup.time_scale);
    } catch (const std::exception& error) {
        return tr("The device cannot be used: %1").arg(text_of(error));
    }
    sessions::SessionPlan plan = setup.plan;
    plan.patient_code = setup.patient.code;
    try {
        recorder_ = std::make_unique<sessions::RunRecorder>(
            *setup.store,
            sessions::NewRun{setup.patient.id, setup.plan_id, sessions::plan_to_json(plan),
                             kinematics::device_profile_to_json(setup.profile), driver->name()});
    } catch (const std::exception& error) {
        return tr("The run could not be opened in the database, so it does not start: %1")
            .arg(text_of(error));
    }
    run_id_ = recorder_->run().id;
    plan_ = plan;
    driver_ = std::move(driver);

    device::StreamerOptions options;
    options.time_scale = setup.time_scale;
    device::StreamerCallbacks callbacks;
    // The streamer calls these on its own thread; the work is done here, on the GUI thread.
    callbacks.on_state = [this](device::StreamerState state, const std::string& why) {
        QMetaObject::invokeMethod(
            this,
            [this, state, why = QString::fromStdString(why)] {
                state_ = state;
                emit state_changed(state, why);
            },
            Qt::QueuedConnection);
    };
    callbacks.on_finished = [this](const device::StreamOutcome& outcome) {
        QMetaObject::invokeMethod(
            this, [this, outcome] { on_finished(outcome); }, Qt::QueuedConnection);
    };
    streamer_ = std::make_unique<device::Streamer>(*driver_, std::move(trajectory), recorder_->writer(),
                                                   options, std::move(callbacks));
    state_ = device::StreamerState::kConnecting;
    streamer_->start();
    emit state_changed(state_, {});
    return {};
}

void RunSession::on_finished(const device::StreamOutcome& outcome) {
    if (!streamer_) {
        return;
    }
    streamer_->wait();
    streamer_.reset();
    const sessions::RecordedRun recorded = recorder_->finish(outcome.outcome);
    recorder_.reset();
    // Not kept: a device left silent after its last setpoint latches a host timeout, so the next run resets
    // and homes it anyway, whatever driver it gets.
    driver_.reset();
    driver_made_for_.clear();
    RunEnding ending;
    ending.run_id = recorded.run_id;
    ending.outcome = outcome.outcome;
    ending.samples_kept = recorded.samples_kept;
    ending.plan_time_s = outcome.progress.plan_time_s;
    ending.fault_reason = QString::fromStdString(outcome.reason);
    ending.log_problem = QString::fromStdString(recorded.log_problem.value_or(std::string()));
    // Worded in run_wording.cpp, so that the run screen can say the same ending again in another language.
    ending.what_happened = ending_what_happened(ending);
    ending.what_was_kept = ending_what_was_kept(ending);
    state_ = device::StreamerState::kFinished;
    emit finished(ending);
}

QString RunSession::home(const QString& device, const kinematics::DeviceProfile& profile, double time_scale) {
    if (device_active()) {
        return tr("The device is busy.");
    }
    try {
        driver_ = driver_for(device, profile, time_scale);
        driver_->connect();
        driver_->reset_faults();
        driver_->home();
    } catch (const std::exception& error) {
        if (driver_) {
            driver_->emergency_stop();
            driver_->disconnect();
        }
        driver_.reset();
        driver_made_for_.clear();
        return tr("Homing did not start: %1").arg(text_of(error));
    }
    homing_started_s_ = wall_seconds();
    homing_time_scale_ = time_scale;
    homing_timer_.start();
    return {};
}

void RunSession::poll_homing() {
    try {
        const device::FeedbackBatch batch = driver_->poll_feedback();
        if (batch.failure) {
            end_homing(QString::fromStdString(*batch.failure));
            return;
        }
        for (const device::Feedback& feedback : batch.feedback) {
            if (device::is_halted(feedback.state)) {
                end_homing(
                    tr("the device halted (%1)")
                        .arg(QString::fromStdString(device::describe_fault_bits(feedback.fault_bits))));
                return;
            }
            if (feedback.state == device::DeviceState::kReady) {
                end_homing({});
                return;
            }
        }
        if ((wall_seconds() - homing_started_s_) * homing_time_scale_ > kHomingTimeoutS) {
            end_homing(tr("the device did not report itself homed within %1 s").arg(kHomingTimeoutS));
            return;
        }
        driver_->heartbeat();  // keeps the device's host watchdog satisfied while it homes
    } catch (const std::exception& error) {
        end_homing(text_of(error));
    }
}

void RunSession::end_homing(const QString& failure) {
    homing_timer_.stop();
    const QString firmware = QString::fromStdString(driver_->capabilities().firmware);
    if (!failure.isEmpty()) {
        driver_->emergency_stop();
    }
    driver_->disconnect();
    if (failure.isEmpty()) {
        // Kept: the device stays homed while disconnected, and the next run's streamer finds it ready.
        emit homed(firmware);
    } else {
        driver_.reset();
        driver_made_for_.clear();
        emit home_failed(failure);
    }
}

std::unique_ptr<device::Driver> RunSession::driver_for(const QString& device,
                                                       const kinematics::DeviceProfile& profile,
                                                       double time_scale) {
    const QString made_for =
        QStringLiteral("%1\n%2\n%3")
            .arg(device, QString::fromStdString(kinematics::device_profile_to_json(profile)))
            .arg(time_scale);
    std::unique_ptr<device::Driver> kept = std::move(driver_);
    if (kept && made_for == driver_made_for_) {
        return kept;
    }
    std::unique_ptr<device::Driver> made =
        device::make_driver(device.toStdString(), kinematics::make_mechanism(profile), time_scale);
    driver_made_for_ = made_for;
    return made;
}

void RunSession::pause() {
    if (streamer_) {
        streamer_->pause();
    }
}

void RunSession::resume() {
    if (streamer_) {
        streamer_->resume();
    }
}

void RunSession::stop() {
    if (streamer_) {
        streamer_->stop();
    }
}

void RunSession::emergency_stop() {
    if (streamer_) {
        streamer_->emergency_stop();
    }
    if (homing()) {
        end_homing(tr("emergency stop pressed during homing"));
    }
}

std::optional<device::StreamProgress> RunSession::progress() const {
    if (!streamer_) {
        return std::nullopt;
    }
    return streamer_->progress();
}

}  // namespace talus::ui
