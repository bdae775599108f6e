#include "talus/clinic/run_service.hpp"

#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>

#include <QCoreApplication>
#include <QDateTime>
#include <QStringList>

#include "talus/clinic/streamer_options_for.hpp"
#include "talus/device/drivers/await_halt.hpp"
#include "talus/device/drivers/device_choice.hpp"
#include "talus/kinematics/device_profile_json.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/plan_validation.hpp"
#include "talus/sessions/run_event_code.hpp"
#include "talus/sessions/trajectory.hpp"

namespace talus::clinic {

namespace {

constexpr int kHomingPollMs = 20;
constexpr double kHomingTimeoutS = 60.0;

QString text_of(const std::exception& error) {
    return QString::fromStdString(error.what());
}

double wall_seconds() {
    return QDateTime::currentMSecsSinceEpoch() / 1000.0;
}

QString speed_out_of_range_words(int percent) {
    return QCoreApplication::translate(
               "talus::clinic::RunService",
               "The speed %1 % is not possible: it goes from %2 % to %3 % of the plan's.")
        .arg(percent)
        .arg(std::lround(device::kMinSpeedFraction * 100.0))
        .arg(std::lround(device::kMaxSpeedFraction * 100.0));
}

/// The patient's latest pain-free range narrows what the plan may do.
sessions::ValidationOptions validation_for(const sessions::SessionStore& store,
                                           const sessions::Patient& patient) {
    sessions::ValidationOptions options;
    if (const std::optional<sessions::RomAssessment> latest = store.latest_assessment(patient.id)) {
        options.patient_range = latest->pain_free;
    }
    // The composer checks the ankle's shift at the patient's own ankle height: so does Start.
    options.ankle_axis_height_m = patient.ankle_axis_height_m;
    return options;
}

/// The foot's clinical angles, in degrees, for the platform's angles in radians.
kinematics::Angles clinical_degrees(const kinematics::Angles& platform_rad, kinematics::FootSide side) {
    return kinematics::clinical_angles(platform_rad, side) * (180.0 / std::numbers::pi);
}

std::string pose_words(const kinematics::Angles& clinical_deg) {
    char text[120];
    std::snprintf(text, sizeof text, "abduction %.1f, dorsiflexion %.1f, eversion %.1f degrees",
                  clinical_deg.x(), clinical_deg.y(), clinical_deg.z());
    return text;
}

/// The pain event's pose as the pain_pressed code's args: the foot's angles, commanded and, when known,
/// measured.
sessions::EventArgs pain_pose_args(const sessions::NewPainEvent& pain) {
    using sessions::event_code::number_arg;
    sessions::EventArgs args{{"commanded_abduction_deg", number_arg(pain.commanded_deg.x())},
                             {"commanded_dorsiflexion_deg", number_arg(pain.commanded_deg.y())},
                             {"commanded_eversion_deg", number_arg(pain.commanded_deg.z())}};
    if (pain.measured_deg) {
        args["measured_abduction_deg"] = number_arg(pain.measured_deg->x());
        args["measured_dorsiflexion_deg"] = number_arg(pain.measured_deg->y());
        args["measured_eversion_deg"] = number_arg(pain.measured_deg->z());
    }
    return args;
}

}  // namespace

RunService::RunService(QObject* parent) : QObject(parent) {
    qRegisterMetaType<talus::device::StreamerState>();
    qRegisterMetaType<talus::clinic::RunEnding>();
    homing_timer_.setInterval(kHomingPollMs);
    connect(&homing_timer_, &QTimer::timeout, this, &RunService::poll_homing);
    measurement_timer_.setInterval(MeasurementWatch::kLookEvery);
    connect(&measurement_timer_, &QTimer::timeout, this, &RunService::watch_run_measurement);
}

RunService::~RunService() {
    shut_down();
}

void RunService::shut_down() {
    if (streamer_) {
        // The streamer's event says the program halted the platform, not that anyone pressed the stop.
        streamer_->emergency_stop(device::Streamer::StopBy::kProgram);
        const device::StreamOutcome outcome = streamer_->wait();
        streamer_.reset();  // so that its queued on_finished does nothing
        measurement_timer_.stop();
        run_log_.reset();
        run_store_ = nullptr;
        recorder_->finish(outcome.outcome);
        recorder_.reset();
    }
    if (homing()) {
        driver_->emergency_stop();
    }
}

std::optional<LogBacklog> RunService::log_backlog() const {
    if (!recorder_) {
        return std::nullopt;
    }
    const sessions::SampleWriter& writer = recorder_->writer();
    return LogBacklog{writer.rows_waiting(), writer.error()};
}

QString RunService::why_clinic_must_wait() const {
    if (running()) {
        return tr(
            "a run is in progress (it logs into this database and moves with this device profile); stop "
            "it or let it finish first");
    }
    if (homing()) {
        return tr(
            "the device is homing with this device profile; wait for it to finish, or press the "
            "emergency stop, first");
    }
    return {};
}

QString RunService::use_device(const DeviceSetup& setup) {
    if (device_active()) {
        return tr("The device is busy.");
    }
    if (driver_ && driver_setup_ == setup) {
        return {};
    }
    drop_driver();
    try {
        driver_ = device::make_driver(setup.device.toStdString(), kinematics::make_mechanism(setup.profile),
                                      setup.time_scale);
    } catch (const std::exception& error) {
        return text_of(error);
    }
    driver_setup_ = setup;
    return {};
}

void RunService::drop_driver() {
    homing_poses_.reset();  // it points into the driver's mechanism
    homing_watch_.reset();
    driver_.reset();
    driver_setup_.reset();
}

std::optional<RunRefusal> RunService::start(sessions::SessionStore& store, const RunRequest& request,
                                            const std::vector<sessions::RunEvent>& notes) {
    using Reason = RunRefusal::Reason;
    if (std::optional<RunRefusal> refused = refuse_while_busy_or_latched()) {
        return refused;
    }
    if (!device::is_valid_speed_fraction(request.speed_percent / 100.0)) {
        return refusal(Reason::kSpeedOutOfRange, speed_out_of_range_words(request.speed_percent));
    }
    const std::optional<int> pain_stop_rule = store.pain_stop_rule(request.patient.id);
    if (const QString why = checklist_refusal(request.checklist, pain_stop_rule); !why.isEmpty()) {
        return refusal(Reason::kChecklistIncomplete, tr("The run does not start: %1 Nothing moved.").arg(why),
                       checklist_refusal_english(request.checklist, pain_stop_rule));
    }
    const kinematics::DeviceProfile& profile = request.device.profile;
    const kinematics::Mechanism mechanism = kinematics::make_mechanism(profile);
    sessions::SessionPlan plan = request.plan;
    plan.patient_code = request.patient.code;
    sessions::Trajectory trajectory;
    try {
        trajectory = sessions::expand_plan(plan, mechanism, request.side);
        sessions::ValidationReport report = sessions::validate_trajectory(
            plan, trajectory, profile, mechanism, validation_for(store, request.patient));
        if (!report.valid()) {
            // The violations are data (report); the console words the first in the clinician's language,
            // the CLI prints the library's English (detail).
            const QString message =
                tr("The plan is not valid for this patient and device (%n invalid "
                   "stretch(es)). Fix it in the composer; nothing moved.",
                   "", static_cast<int>(report.violations.size()));
            RunRefusal refused = refusal(Reason::kPlanInvalid, message, report.violations.front().message);
            refused.report = std::move(report);
            return refused;
        }
    } catch (const std::exception& error) {
        return refusal(Reason::kPlanUnplayable, tr("The plan cannot be played: %1").arg(text_of(error)),
                       error.what());
    }
    if (const QString problem = use_device(request.device); !problem.isEmpty()) {
        return refusal(Reason::kDeviceUnusable, tr("The device cannot be used: %1").arg(problem),
                       problem.toStdString());
    }
    try {
        recorder_ = std::make_unique<sessions::RunRecorder>(
            store,
            sessions::NewRun{request.patient.id, request.plan_id, sessions::plan_to_json(plan),
                             kinematics::device_profile_to_json(profile), driver_->name(), request.side});
    } catch (const std::exception& error) {
        return refusal(
            Reason::kLogNotOpened,
            tr("The run could not be opened in the database, so it does not start: %1").arg(text_of(error)),
            error.what());
    }
    for (sessions::RunEvent note : notes) {
        note.t_s = 0.0;
        recorder_->writer().push(note);
    }
    recorder_->writer().push(checklist_event(request.checklist, request.side));
    try {
        store.record_pain(request.patient.id, recorder_->run().id, {request.checklist.pain_before, {}});
    } catch (const std::exception& error) {
        // The run is open and its checklist event holds the rating; say in the log that the field is not.
        recorder_->writer().push(
            sessions::RunEvent{0.0,
                               sessions::EventKind::kNote,
                               std::string("The pain before could not be stored: ") + error.what(),
                               std::string(sessions::event_code::kPainBeforeNotStored),
                               {{"error", error.what()}}});
    }
    run_store_ = &store;
    run_side_ = request.side;
    pain_stop_rule_ = pain_stop_rule;
    const std::string side_name(kinematics::kFootSideNames.name(request.side));
    recorder_->writer().push(sessions::RunEvent{
        0.0,
        sessions::EventKind::kNote,
        "Foot on the platform: " + side_name + " (the plan is mirrored onto the platform for it).",
        std::string(sessions::event_code::kFootOnPlatform),
        {{"side", side_name}}});
    latest_run_ =
        RunInfo{recorder_->run().id, plan, driver_->name(), trajectory.duration_s(), trajectory.rate_hz};
    jog_request_.reset();
    run_log_ = std::make_unique<StoreRunLog>(recorder_->writer());
    device::StreamerOptions options = streamer_options_for(plan, request.device.time_scale);
    options.speed_fraction = request.speed_percent / 100.0;
    latest_speed_percent_ = request.speed_percent;
    begin_streaming(
        std::make_unique<device::Streamer>(*driver_, std::move(trajectory), *run_log_, options, callbacks()));
    return std::nullopt;
}

std::optional<RunRefusal> RunService::refuse_while_busy_or_latched() const {
    using Reason = RunRefusal::Reason;
    if (device_active()) {
        return refusal(Reason::kDeviceBusy,
                       tr("The device is busy: wait for it or press the emergency stop."));
    }
    if (latch_) {
        return refusal(Reason::kAwaitingAcknowledge,
                       tr("The run does not start: %1 Nothing moved.").arg(latched_words()));
    }
    return std::nullopt;
}

void RunService::begin_streaming(std::unique_ptr<device::Streamer> streamer) {
    streamer_ = std::move(streamer);
    state_ = device::StreamerState::kConnecting;
    measurement_.forget();  // the platform moves now; only this run's reports say where it is
    feedback_seen_ = 0;
    measurement_timer_.start();
    streamer_->start();
    emit state_changed(state_, {});
}

device::StreamerCallbacks RunService::callbacks() {
    device::StreamerCallbacks callbacks;
    // The streamer calls these on its own thread; the work is done here, on the service's thread.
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
    return callbacks;
}

void RunService::on_finished(const device::StreamOutcome& outcome) {
    if (!streamer_) {
        return;
    }
    streamer_->wait();
    measurement_timer_.stop();
    watch_run_measurement();  // the last answers, which came after the last look
    measurement_.reports_ended();
    streamer_.reset();
    run_log_.reset();
    run_store_ = nullptr;
    const sessions::RecordedRun recorded = recorder_->finish(outcome.outcome);
    recorder_.reset();
    // Kept only where the device itself holds where the run left it, so that a jog can start from there:
    // after an emergency stop, or a jog, on a device that holds in place. Otherwise a device left silent
    // after its last setpoint latches a host timeout, and the next run resets and homes it anyway.
    const bool was_jog = latest_run_ && latest_run_->jog;
    const bool holds_in_place = driver_ && driver_->capabilities().can_hold_in_place() &&
                                (outcome.outcome == sessions::RunOutcome::kEmergencyStop ||
                                 (was_jog && outcome.outcome != sessions::RunOutcome::kDeviceFault));
    if (!holds_in_place) {
        drop_driver();
    }
    RunEnding ending;
    ending.jog = was_jog;
    ending.run_id = recorded.run_id;
    ending.outcome = outcome.outcome;
    ending.reason = outcome.reason;
    ending.fault = outcome.fault;
    ending.progress = outcome.progress;
    ending.samples_kept = recorded.samples_kept;
    ending.log_problem = recorded.log_problem;
    state_ = device::StreamerState::kFinished;
    if (outcome.outcome == sessions::RunOutcome::kEmergencyStop ||
        outcome.outcome == sessions::RunOutcome::kDeviceFault) {
        StopLatch latched;
        latched.cause = outcome.outcome == sessions::RunOutcome::kEmergencyStop
                            ? StopLatch::Cause::kEmergencyStop
                            : StopLatch::Cause::kDeviceFault;
        latched.reason = outcome.reason;
        latched.halt_unconfirmed = ending.halt_unconfirmed();
        latched.run_id = recorded.run_id;
        latched.plan_time_s = outcome.progress.plan_time_s;
        latch(std::move(latched));
    }
    emit finished(ending);
}

void RunService::watch_run_measurement() {
    if (!streamer_) {
        return;
    }
    const device::StreamProgress progress = streamer_->progress();
    if (progress.feedback_received > feedback_seen_ && progress.measured_m) {
        feedback_seen_ = progress.feedback_received;
        measurement_.report(*progress.measured_m, progress.measured_angles_rad,
                            MeasurementWatch::Clock::now());
    }
}

MeasuredPose RunService::measured_pose() const {
    return measurement_.at(MeasurementWatch::Clock::now());
}

void RunService::latch(StopLatch latched) {
    latch_ = std::move(latched);
    emit latch_changed();
}

void RunService::acknowledge() {
    if (!latch_) {
        return;
    }
    latch_.reset();
    emit latch_changed();
}

QString RunService::latched_words() const {
    if (latch_ && latch_->halt_unconfirmed) {
        return tr(
            "the device did not confirm that it stopped: use the platform's hardware emergency stop, "
            "check the patient, then press Acknowledge.");
    }
    const QString what = latch_ && latch_->cause == StopLatch::Cause::kDeviceFault ? tr("a device fault")
                                                                                   : tr("an emergency stop");
    return tr("the platform was halted by %1 and nobody has acknowledged it yet. Check the patient, then "
              "press Acknowledge.")
        .arg(what);
}

QString RunService::home(const DeviceSetup& setup) {
    if (device_active()) {
        return tr("The device is busy.");
    }
    if (latch_) {
        return tr("Homing does not start: %1").arg(latched_words());
    }
    if (const QString problem = use_device(setup); !problem.isEmpty()) {
        return tr("Homing did not start: %1").arg(problem);
    }
    try {
        driver_->connect();
        driver_->reset_faults();
        driver_->home();
    } catch (const std::exception& error) {
        driver_->emergency_stop();
        driver_->disconnect();
        drop_driver();
        return tr("Homing did not start: %1").arg(text_of(error));
    }
    measurement_.forget();  // the platform moves now; only the homing move's reports say where it is
    homing_poses_.emplace(driver_->mechanism());
    homing_watch_.emplace(driver_->capabilities().home_lengths_m);
    homing_started_s_ = wall_seconds();
    homing_time_scale_ = setup.time_scale;
    homing_timer_.start();
    emit homing_started();
    return {};
}

void RunService::poll_homing() {
    try {
        const device::FeedbackBatch batch = driver_->poll_feedback();
        if (batch.failure) {
            end_homing(QString::fromStdString(*batch.failure));
            return;
        }
        const double elapsed_s = (wall_seconds() - homing_started_s_) * homing_time_scale_;
        for (const device::Feedback& feedback : batch.feedback) {
            measurement_.report(feedback.measured_m,
                                homing_poses_->solve(feedback.measured_m, "a homing report").angles_rad,
                                MeasurementWatch::Clock::now());
            homing_watch_->report(feedback.measured_m, elapsed_s);
            if (device::is_halted(feedback.state)) {
                end_homing(tr("the device halted (%1)%2")
                               .arg(QString::fromStdString(device::describe_fault_bits(feedback.fault_bits)),
                                    legs_short_of_home_words()));
                return;
            }
            if (feedback.state == device::DeviceState::kReady) {
                end_homing({});
                return;
            }
        }
        if (homing_watch_->stalled(elapsed_s)) {
            // Not a minute of waiting for nothing: no actuator moves, and one is not home.
            end_homing(tr("no actuator has moved for %1 s%2")
                           .arg(HomingWatch::kStalledAfterS)
                           .arg(legs_short_of_home_words()));
            return;
        }
        if (elapsed_s > kHomingTimeoutS) {
            end_homing(tr("the device did not report itself homed within %1 s%2")
                           .arg(kHomingTimeoutS)
                           .arg(legs_short_of_home_words()));
            return;
        }
        driver_->heartbeat();  // keeps the device's host watchdog satisfied while it homes
    } catch (const std::exception& error) {
        end_homing(text_of(error));
    }
}

QString RunService::legs_short_of_home_words() const {
    QStringList words;
    const auto legs = homing_watch_ ? homing_watch_->legs() : std::nullopt;
    for (const int leg : homing_watch_ ? homing_watch_->legs_short_of_home() : std::vector<int>{}) {
        words << tr("actuator %1 is %2 mm short of its home position")
                     .arg(leg + 1)
                     .arg((*legs)[static_cast<std::size_t>(leg)].to_go_m * 1000.0, 0, 'f', 1);
    }
    return words.isEmpty() ? QString() : QStringLiteral(": ") + words.join(QStringLiteral("; "));
}

std::optional<std::array<HomingWatch::Leg, 3>> RunService::homing_legs() const {
    if (!homing() || !homing_watch_) {
        return std::nullopt;
    }
    return homing_watch_->legs();
}

void RunService::end_homing(QString failure, StopLatch::Cause cause) {
    homing_timer_.stop();
    measurement_.reports_ended();
    const QString firmware = QString::fromStdString(driver_->capabilities().firmware);
    bool halt_unconfirmed = false;
    if (!failure.isEmpty()) {
        // A homing move has no streamer to wait for the stop's answer: wait here, as briefly as the
        // watchdog allows a run to.
        if (device::await_halt(*driver_, driver_->emergency_stop(), device::Watchdog::kDefaultBound)) {
            halt_unconfirmed = true;
            cause = StopLatch::Cause::kDeviceFault;
            failure = tr("%1; then the device did not confirm that it stopped: use the platform's hardware "
                         "emergency stop")
                          .arg(failure);
        }
    }
    driver_->disconnect();
    if (failure.isEmpty()) {
        // Kept: the device stays homed while disconnected, and the next run's streamer finds it ready.
        emit homed(firmware);
    } else {
        drop_driver();
        StopLatch latched;
        latched.cause = cause;
        latched.halt_unconfirmed = halt_unconfirmed;
        latched.during_homing = true;
        if (cause == StopLatch::Cause::kDeviceFault) {
            latched.reason = failure.toStdString();
        }
        latch(std::move(latched));
        emit home_failed(failure);
    }
}

void RunService::pause() {
    if (streamer_) {
        streamer_->pause();
    }
}

void RunService::resume() {
    if (streamer_) {
        streamer_->resume();
    }
}

void RunService::stop() {
    if (streamer_) {
        streamer_->stop();
    }
}

std::optional<sessions::PainEvent> RunService::report_pain(QString* problem) {
    if (!streamer_ || run_store_ == nullptr) {
        return std::nullopt;
    }
    streamer_->pause();  // first: the platform slows to a hold whatever the log does
    const device::StreamProgress progress = streamer_->progress();
    sessions::NewPainEvent pain;
    pain.t_s = progress.run_time_s;
    if (progress.commanded) {
        pain.commanded_deg = clinical_degrees(progress.commanded->angles_rad, run_side_);
    }
    if (const MeasuredPose measured = measured_pose(); measured.fresh() && measured.angles_rad) {
        pain.measured_deg = clinical_degrees(*measured.angles_rad, run_side_);
    }
    std::string words = "Pain button pressed at " + pose_words(pain.commanded_deg) + " (commanded)";
    words += pain.measured_deg ? "; measured " + pose_words(*pain.measured_deg) : "; no current measurement";
    recorder_->writer().push(
        sessions::RunEvent{pain.t_s, sessions::EventKind::kPain, words + ". The platform slows to a hold.",
                           std::string(sessions::event_code::kPainPressed), pain_pose_args(pain)});
    try {
        const sessions::PainEvent event = run_store_->add_pain_event(recorder_->run().id, pain);
        emit pain_reported(event);
        return event;
    } catch (const std::exception& error) {
        if (problem != nullptr) {
            *problem = text_of(error);
        }
        return std::nullopt;
    }
}

PainRated RunService::rate_pain(sessions::SessionStore& store, std::int64_t pain_event_id, int rating) {
    store.rate_pain_event(pain_event_id, rating);
    const bool during_run = streamer_ && recorder_ && run_store_ == &store && [&] {
        for (const sessions::PainEvent& event : store.pain_events(recorder_->run().id)) {
            if (event.id == pain_event_id) {
                return true;
            }
        }
        return false;
    }();
    PainRated rated;
    rated.stop_rule = during_run ? pain_stop_rule_ : std::nullopt;
    if (!during_run) {
        return rated;
    }
    const double t_s = streamer_->progress().run_time_s;
    recorder_->writer().push(sessions::RunEvent{t_s,
                                                sessions::EventKind::kPain,
                                                "Pain rated " + std::to_string(rating) + "/10.",
                                                std::string(sessions::event_code::kPainRated),
                                                {{"rating", std::to_string(rating)}}});
    if (sessions::pain_reaches_stop_rule(rating, pain_stop_rule_)) {
        recorder_->writer().push(sessions::RunEvent{
            t_s,
            sessions::EventKind::kPain,
            "Pain " + std::to_string(rating) + "/10 reaches the patient's stop rule (" +
                std::to_string(*pain_stop_rule_) + "): the session is stopped.",
            std::string(sessions::event_code::kPainStopRuleReached),
            {{"rating", std::to_string(rating)}, {"stop_at", std::to_string(*pain_stop_rule_)}}});
        rated.stops_session = true;
        streamer_->stop();
    }
    return rated;
}

void RunService::emergency_stop() {
    if (streamer_) {
        streamer_->emergency_stop();
    }
    if (homing()) {
        end_homing(tr("emergency stop pressed during homing"), StopLatch::Cause::kEmergencyStop);
    }
}

QString RunService::set_speed(int percent) {
    if (!device::is_valid_speed_fraction(percent / 100.0)) {
        return speed_out_of_range_words(percent);
    }
    if (!streamer_) {
        return tr("No run is playing: the speed is set for the next one when it starts.");
    }
    streamer_->set_speed(percent / 100.0);
    latest_speed_percent_ = percent;
    return {};
}

int RunService::speed_percent() const {
    return latest_speed_percent_;
}

std::optional<device::StreamProgress> RunService::progress() const {
    if (!streamer_) {
        return std::nullopt;
    }
    return streamer_->progress();
}

}  // namespace talus::clinic
