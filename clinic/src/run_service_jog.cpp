// RunService's jog and the range measured on the device (run_service.hpp): the same driver, latch,
// emergency stop and log as a run, with a jog's streamer.
#include <cmath>
#include <cstdio>

#include <QCoreApplication>
#include <QStringList>

#include "talus/clinic/jog_step_check.hpp"
#include "talus/clinic/run_service.hpp"
#include "talus/kinematics/angles.hpp"
#include "talus/kinematics/device_profile_json.hpp"
#include "talus/sessions/run_event_code.hpp"

namespace talus::clinic {
namespace {

constexpr double kJogRateHz = 100.0;

QString text_of(const std::exception& error) {
    return QString::fromStdString(error.what());
}

/// A jog run's frozen "plan": its settings, with the name every run has.
std::string jog_json(const JogRequest& request) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "{\"name\": \"Jog\", \"jog\": {\"speed_deg_s\": %.3f, \"side\": \"%s\", "
                  "\"home_when_needed\": %s}}",
                  request.speed_deg_s, std::string(kinematics::kFootSideNames.name(request.side)).c_str(),
                  request.home_when_needed ? "true" : "false");
    return text;
}

PoseLimits jog_limits_for(const kinematics::DeviceProfile& profile) {
    PoseLimits limits;
    limits.clinical_range = profile.clinical_range();
    return limits;  // no pain-free range: a jog is how it is measured (jog_step_check.hpp)
}

}  // namespace

std::optional<RunRefusal> RunService::start_jog(sessions::SessionStore& store, const JogRequest& request) {
    using Reason = RunRefusal::Reason;
    if (std::optional<RunRefusal> refused = refuse_while_busy_or_latched()) {
        return refused;
    }
    if (!(request.speed_deg_s > 0.0 && request.speed_deg_s <= device::kMaxJogAngularSpeed_deg_s)) {
        return refusal(Reason::kSpeedOutOfRange,
                       tr("The jog speed %1°/s is not possible: it is above 0 and at most %2°/s.")
                           .arg(request.speed_deg_s)
                           .arg(device::kMaxJogAngularSpeed_deg_s));
    }
    if (const QString problem = use_device(request.device); !problem.isEmpty()) {
        return refusal(Reason::kDeviceUnusable, tr("The device cannot be used: %1").arg(problem),
                       problem.toStdString());
    }
    const kinematics::DeviceProfile& profile = request.device.profile;
    try {
        sessions::NewRun run{request.patient.id, std::nullopt,
                             jog_json(request),  kinematics::device_profile_to_json(profile),
                             driver_->name(),    request.side};
        run.kind = sessions::RunKind::kJog;
        recorder_ = std::make_unique<sessions::RunRecorder>(store, run);
    } catch (const std::exception& error) {
        return refusal(
            Reason::kLogNotOpened,
            tr("The jog could not be opened in the database, so it does not start: %1").arg(text_of(error)),
            error.what());
    }
    char note[160];
    std::snprintf(note, sizeof note, "Jog at %.1f degrees a second; foot on the platform: %s.",
                  request.speed_deg_s, std::string(kinematics::kFootSideNames.name(request.side)).c_str());
    recorder_->writer().push(
        sessions::RunEvent{0.0,
                           sessions::EventKind::kNote,
                           note,
                           std::string(sessions::event_code::kJogStarted),
                           {{"speed_deg_s", sessions::event_code::number_arg(request.speed_deg_s)},
                            {"side", std::string(kinematics::kFootSideNames.name(request.side))}}});
    run_store_ = &store;
    run_side_ = request.side;
    pain_stop_rule_.reset();
    sessions::SessionPlan named;
    named.name = "Jog";
    latest_run_ = RunInfo{recorder_->run().id, named, driver_->name(), 0.0, kJogRateHz, true};
    jog_request_ = request;
    run_log_ = std::make_unique<StoreRunLog>(recorder_->writer());
    device::JogSettings settings;
    settings.rate_hz = kJogRateHz;
    settings.angular_speed_deg_s = request.speed_deg_s;
    settings.home_when_needed = request.home_when_needed;
    settings.check_step =
        jog_step_check(kinematics::make_mechanism(profile), jog_limits_for(profile), request.side);
    device::StreamerOptions options;
    options.time_scale = request.device.time_scale;
    begin_streaming(
        std::make_unique<device::Streamer>(*driver_, std::move(settings), *run_log_, options, callbacks()));
    return std::nullopt;
}

bool RunService::jog(JogDirection direction) {
    return jogging() && streamer_->jog(device_jog_move(direction, jog_request_->side));
}

bool RunService::jog_actuator(int leg, int direction) {
    return jogging() && streamer_->jog(device::JogMove{device::JogMove::Target::kLeg, leg, direction});
}

void RunService::end_jog_move() {
    if (jogging()) {
        streamer_->end_jog_move();
    }
}

QString RunService::jog_held_words() const {
    if (!jogging()) {
        return {};
    }
    const device::StreamProgress progress = streamer_->progress();
    if (!progress.jog_held_because) {
        return {};
    }
    // Judged again here, for the words in the clinician's language: the step the held control asks for.
    if (progress.jog_move && progress.jog_move->target == device::JogMove::Target::kAngle &&
        progress.commanded) {
        const kinematics::Angles from_rad = progress.commanded->angles_rad;
        kinematics::Angles to_rad = from_rad;
        to_rad[progress.jog_move->index] +=
            progress.jog_move->direction * kinematics::radians(jog_request_->speed_deg_s) / kJogRateHz;
        if (const std::optional<JogHold> hold =
                judge_jog_step(driver_->mechanism(), jog_limits_for(jog_request_->device.profile), run_side_,
                               from_rad, to_rad)) {
            return jog_hold_words(*hold);
        }
    }
    return tr("Held: the platform's actuators or joints go no further this way.");
}

QString RunService::mark_range(JogDirection direction) {
    if (!jogging() || state_ != device::StreamerState::kJogging) {
        return tr("A range is marked during a jog, where the patient says stop.");
    }
    const MeasuredPose measured = measured_pose();
    if (!measured.fresh() || !measured.angles_rad) {
        return tr("No current measurement of the platform's pose: nothing was marked.");
    }
    const int axis = jog_axis(direction);
    const double clinical_deg =
        kinematics::degrees(kinematics::clinical_angles(*measured.angles_rad, run_side_)[axis]);
    range_.mark(direction, clinical_deg);
    range_jog_run_id_ = latest_run_->run_id;
    char note[120];
    std::snprintf(note, sizeof note, "Range marked: %s stops at %.1f degrees (measured).",
                  jog_direction_name(direction), clinical_deg);
    recorder_->writer().push(
        sessions::RunEvent{streamer_->progress().run_time_s,
                           sessions::EventKind::kNote,
                           note,
                           std::string(sessions::event_code::kRangeMarked),
                           {{"direction", jog_direction_name(direction)},
                            {"angle_deg", sessions::event_code::number_arg(clinical_deg)}}});
    return {};
}

std::optional<sessions::RomAssessment> RunService::save_range_measurement(sessions::SessionStore& store,
                                                                          const sessions::Patient& patient,
                                                                          const std::string& notes,
                                                                          QString* problem) {
    const auto fail = [problem](QString why) {
        if (problem) {
            *problem = std::move(why);
        }
        return std::nullopt;
    };
    if (range_.empty() || !jog_request_) {
        return fail(tr("Nothing is marked: jog each direction and mark where the patient says stop."));
    }
    if (jog_request_->patient.id != patient.id) {
        // Marks are one patient's ankle: never another's assessment.
        return fail(tr("The marks were made with %1 on the platform, not %2: jog again with this patient.")
                        .arg(QString::fromStdString(jog_request_->patient.code),
                             QString::fromStdString(patient.code)));
    }
    const MeasuredRange measured = range_.range(store.latest_assessment(patient.id));
    if (!measured.missing.empty()) {
        QStringList names;
        for (const JogDirection direction : measured.missing) {
            names << jog_direction_words(direction);
        }
        return fail(
            tr("Mark both directions of an axis, or neither to keep its last assessment. Not marked: %1.")
                .arg(names.join(", ")));
    }
    if (!measured.crossed_axes.empty()) {
        return fail(
            tr("The marks of one axis are the wrong way round (each direction's mark must lie on its own "
               "side): mark them again."));
    }
    std::string all_notes = notes;
    if (!measured.carried_note.empty()) {
        all_notes += (all_notes.empty() ? "" : "\n") + measured.carried_note;
    }
    sessions::AssessmentOrigin origin;
    origin.source = sessions::AssessmentSource::kDevice;
    origin.jog_speed_deg_s = jog_request_->speed_deg_s;
    origin.jog_run_id = range_jog_run_id_;
    try {
        const sessions::RomAssessment saved =
            store.add_assessment(patient.id, *measured.range, all_notes, std::nullopt, origin);
        range_.clear();
        range_jog_run_id_.reset();
        return saved;
    } catch (const std::exception& error) {
        return fail(tr("The assessment was not recorded: %1").arg(text_of(error)));
    }
}

}  // namespace talus::clinic
