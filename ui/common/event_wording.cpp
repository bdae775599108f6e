#include "common/event_wording.hpp"

#include <optional>

#include <QCoreApplication>
#include <QStringList>

#include "common/clinical_labels.hpp"
#include "common/exercise_wording.hpp"
#include "talus/clinic/jog_direction.hpp"
#include "talus/kinematics/angles.hpp"
#include "talus/sessions/run_event_code.hpp"

namespace talus::ui {

namespace {

namespace code = sessions::event_code;

// lupdate files free-function tr() calls under the enclosing namespace, so that is the context the .ts
// files hold these messages in.
QString tr(const char* text) {
    return QCoreApplication::translate("talus::ui", text);
}

/// Reads an event's args; any that is missing or unreadable makes the wording fall back to the message.
class Args {
  public:
    explicit Args(const sessions::EventArgs& args) : args_(args) {}

    QString text(const char* name) {
        const auto found = args_.find(name);
        if (found == args_.end()) {
            complete_ = false;
            return {};
        }
        return QString::fromStdString(found->second);
    }
    bool has(const char* name) const { return args_.find(name) != args_.end(); }
    double number(const char* name) {
        bool ok = false;
        const double value = text(name).toDouble(&ok);  // QString::toDouble reads the C locale
        complete_ = complete_ && ok;
        return ok ? value : 0.0;
    }
    bool yes(const char* name) { return text(name) == QStringLiteral("yes"); }
    kinematics::FootSide side(const char* name) {
        const std::optional<kinematics::FootSide> side =
            kinematics::kFootSideNames.from_name(text(name).toStdString());
        complete_ = complete_ && side.has_value();
        return side.value_or(kinematics::FootSide::kRight);
    }
    /// A foot's clinical angles from three args named prefix + "abduction_deg" and so on.
    kinematics::Angles foot_angles(const std::string& prefix) {
        return {number((prefix + "abduction_deg").c_str()), number((prefix + "dorsiflexion_deg").c_str()),
                number((prefix + "eversion_deg").c_str())};
    }
    /// An arg that is there but names nothing this console knows.
    void mark_unreadable() { complete_ = false; }
    bool complete() const { return complete_; }

  private:
    const sessions::EventArgs& args_;
    bool complete_ = true;
};

QString side_words(kinematics::FootSide side) {
    return side == kinematics::FootSide::kLeft ? tr("left foot") : tr("right foot");
}

QString yes_no_words(bool yes) {
    return yes ? tr("yes") : tr("no");
}

QString percent_text(double percent) {
    return tr("%1 %").arg(percent, 0, 'f', 0);
}

QString stop_words(const QString& code_text, Args& args) {
    const bool before_motion = args.has("before_motion") && args.yes("before_motion");
    if (code_text == QLatin1String(code::kStoppedLogFailure)) {
        const QString error = args.text("error");
        return before_motion
                   ? tr("Stopped before anything moved: the run's log could not be written (%1).").arg(error)
                   : tr("Stopping: the run's log could not be written (%1).").arg(error);
    }
    return before_motion ? tr("Stopped by the clinician before anything moved.")
                         : tr("Stopped by the clinician; the platform returns to neutral.");
}

QString checklist_words(Args& args) {
    const QString pain =
        args.has("pain_before") ? tr("%1/10").arg(args.text("pain_before")) : tr("not rated");
    return tr("Pre-session checklist: foot on the platform confirmed: %1 (%2); foot strapped: %3; pain-free "
              "limits confirmed today: %4; pain before: %5.")
        .arg(yes_no_words(args.yes("side_confirmed")), side_words(args.side("side")),
             yes_no_words(args.yes("strapped")), yes_no_words(args.yes("limits_confirmed")), pain);
}

QString pain_pressed_words(Args& args) {
    const QString commanded = describe_pose(args.foot_angles("commanded_"));
    if (!args.has("measured_dorsiflexion_deg")) {
        return tr("Pain button pressed at %1 (commanded; no current measurement). The platform slows to a "
                  "hold.")
            .arg(commanded);
    }
    return tr("Pain button pressed at %1 (commanded), measured %2. The platform slows to a hold.")
        .arg(commanded, describe_pose(args.foot_angles("measured_")));
}

QString jog_end_words(Args& args, kinematics::FootSide side) {
    const Eigen::Vector3d platform_deg(args.number("psi_deg"), args.number("theta_deg"),
                                       args.number("phi_deg"));
    return tr("The jog ended at %1.").arg(describe_pose(kinematics::clinical_angles(platform_deg, side)));
}

QString range_marked_words(Args& args) {
    const QString name = args.text("direction");
    for (const clinic::JogDirection direction : clinic::kJogDirections) {
        if (name == QLatin1String(clinic::jog_direction_name(direction))) {
            return tr("Range marked: %1 stops at %2° (measured).")
                .arg(clinic::jog_direction_words(direction))
                .arg(args.number("angle_deg"), 0, 'f', 1);
        }
    }
    args.mark_unreadable();  // a direction this console does not know: the message says it
    return {};
}

/// A fault bit's protocol name in words; the name itself for one this console does not know.
QString fault_bit_words(const QString& name) {
    if (name == QLatin1String("host_timeout")) {
        return tr("the device heard nothing from the console in time");
    }
    if (name == QLatin1String("stroke_limit")) {
        return tr("a command beyond an actuator's stroke");
    }
    if (name == QLatin1String("speed_limit")) {
        return tr("a command faster than the actuators may move");
    }
    if (name == QLatin1String("actuator_stall")) {
        return tr("an actuator stalled");
    }
    if (name == QLatin1String("bad_frames")) {
        return tr("too many garbled messages from the console");
    }
    if (name == QLatin1String("hardware_stop")) {
        return tr("the hardware stop button");
    }
    if (name == QLatin1String("queue_underrun")) {
        return tr("its queue of timed commands ran dry");
    }
    if (name == QLatin1String("queue_rejected")) {
        return tr("a timed command its queue could not take");
    }
    if (name == QLatin1String("internal")) {
        return tr("an internal fault of its controller");
    }
    return name;
}

/// A state the device claimed (device_status.cpp's names) in the clinician's words.
QString device_state_words(const QString& name) {
    if (name == QLatin1String("moving")) {
        return tr("moving");
    }
    if (name == QLatin1String("ready")) {
        return tr("holding a position, ready to move");
    }
    if (name == QLatin1String("idle")) {
        return tr("idle, not homed");
    }
    if (name == QLatin1String("homing")) {
        return tr("homing");
    }
    return name;
}

/// Why the device's halt is not confirmed (a halt_unconfirmed fault's args).
QString halt_unconfirmed_words(Args& args) {
    const QString why = args.text("why");
    if (why == QLatin1String("not_halted")) {
        return tr("THE DEVICE DID NOT CONFIRM THAT IT STOPPED: it answered the stop saying it is %1")
            .arg(device_state_words(args.text("state")));
    }
    if (why == QLatin1String("not_sent")) {
        return tr("THE DEVICE DID NOT CONFIRM THAT IT STOPPED: the stop could not be sent to it");
    }
    if (why == QLatin1String("link_lost")) {
        return tr("THE DEVICE DID NOT CONFIRM THAT IT STOPPED: the connection failed before it answered");
    }
    return tr("THE DEVICE DID NOT CONFIRM THAT IT STOPPED: no answer to the stop within %1 ms")
        .arg(args.number("bound_ms"), 0, 'f', 0);
}

/// The cause of a device_fault in words; empty when there is none this console knows (the caller then
/// falls back to the logged words).
QString cause_words(Args& args) {
    if (!args.has("cause")) {
        return {};
    }
    namespace cause = code::fault_cause;
    const QString name = args.text("cause");
    const auto is = [&name](std::string_view known) { return name == QLatin1String(known); };
    if (is(cause::kDeviceFaults)) {
        QStringList bits;
        for (const QString& bit : args.text("fault_bits").split(QStringLiteral(", "), Qt::SkipEmptyParts)) {
            bits << fault_bit_words(bit);
        }
        return tr("the device reported %1").arg(bits.join(QStringLiteral("; ")));
    }
    if (is(cause::kDeviceHalted)) {
        return tr("the device halted itself without saying why");
    }
    if (is(cause::kDeviceAnswer)) {
        return tr("the device's answer could not be believed (its lengths, clock or state)");
    }
    if (is(cause::kLimiter)) {
        return tr(
            "the console's safety limiter refused a command, which never reached the device, and halted "
            "it");
    }
    if (is(cause::kLink)) {
        return tr("the connection to the device failed");
    }
    if (is(cause::kNoAnswer)) {
        if (args.has("waited_ms") && args.has("bound_ms")) {
            return tr("the device did not answer for %1 ms (the bound is %2 ms)")
                .arg(args.number("waited_ms"), 0, 'f', 0)
                .arg(args.number("bound_ms"), 0, 'f', 0);
        }
        return tr("the device stopped answering");
    }
    if (is(cause::kNotFollowing)) {
        return tr("actuator %1 did not follow its command: %2 mm off (the bound is %3 mm), a stalled "
                  "actuator "
                  "or a drifting sensor")
            .arg(args.text("actuator"))
            .arg(args.number("error_mm"), 0, 'f', 1)
            .arg(args.number("bound_mm"), 0, 'f', 1);
    }
    if (is(cause::kMotionNotFollowed)) {
        return tr("actuator %1 made %2 % of the %3 mm it was commanded to move: the platform did not follow "
                  "the motion")
            .arg(args.text("actuator"))
            .arg(args.number("followed_percent"), 0, 'f', 0)
            .arg(args.number("commanded_mm"), 0, 'f', 1);
    }
    if (is(cause::kNotSettled)) {
        return tr("the device did not say it holds at the end of the motion within %1 ms")
            .arg(args.number("bound_ms"), 0, 'f', 0);
    }
    if (is(cause::kHaltUnconfirmed)) {
        return halt_unconfirmed_words(args);
    }
    if (is(cause::kQueueRanDry)) {
        return tr("the console fell behind the device's queue of timed commands");
    }
    if (is(cause::kHomingTimeout)) {
        return tr("homing did not finish within %1 s").arg(args.number("timeout_s"), 0, 'f', 0);
    }
    if (is(cause::kPoseUnknown)) {
        return tr("the platform's pose could not be told from its measured lengths");
    }
    if (is(cause::kClockUnknown)) {
        return tr("the device's clock was not known yet, so nothing could be queued");
    }
    if (is(cause::kSetup)) {
        return tr("the device cannot play this run as it is set up");
    }
    if (is(cause::kProgram)) {
        return tr("the console's own program failed");
    }
    return {};
}

/// The words for a known code; empty for an unknown one.
QString coded_words(const QString& code_text, Args& args, kinematics::FootSide side) {
    const auto is = [&code_text](std::string_view name) { return code_text == QLatin1String(name); };
    if (is(code::kSpeedAtStart)) {
        return tr("The run started at %1 of the plan's speed.").arg(percent_text(args.number("percent")));
    }
    if (is(code::kSpeedChanged)) {
        return tr("Speed set to %1 of the plan's (was %2) at %3 of the plan.")
            .arg(percent_text(args.number("percent")), percent_text(args.number("was_percent")),
                 clock_text(args.number("plan_time_s")));
    }
    if (is(code::kPausedAt)) {
        return tr("Paused at %1 of the plan.").arg(clock_text(args.number("plan_time_s")));
    }
    if (is(code::kResumedAt)) {
        return tr("Resumed at %1 of the plan.").arg(clock_text(args.number("plan_time_s")));
    }
    if (is(code::kStoppedByUser) || is(code::kStoppedLogFailure)) {
        return stop_words(code_text, args);
    }
    if (is(code::kStoppedAtNeutral)) {
        return tr("Back at neutral after the stop.");
    }
    if (is(code::kCompleted)) {
        return tr("The session is complete.");
    }
    if (is(code::kHaltedAsTheProgramClosed)) {
        return tr(
            "Emergency stop by the program: the console closed while the run played and halted the "
            "platform itself; nobody pressed the stop.");
    }
    if (is(code::kEmergencyStopByUser)) {
        return tr("Emergency stop pressed: the platform halted where it was.");
    }
    if (is(code::kDeviceFault)) {
        if (args.has("cause") && args.text("cause") == QLatin1String(code::fault_cause::kHaltUnconfirmed)) {
            // Never "the platform was halted": nobody knows that it was.
            return tr("%1. Use the platform's hardware emergency stop.").arg(halt_unconfirmed_words(args));
        }
        const QString cause = cause_words(args);
        return cause.isEmpty() ? tr("Device fault: the platform was halted (the device layer says: %1).")
                                     .arg(args.text("reason"))
                               : tr("Device fault: %1. The platform was halted.").arg(cause);
    }
    if (is(code::kJogEndedBeforeStart)) {
        return tr("The jog ended before it moved.");
    }
    if (is(code::kJogEndedAt)) {
        return jog_end_words(args, side);
    }
    if (is(code::kFootOnPlatform)) {
        return tr("Foot on the platform: %1 (the plan is mirrored onto the platform for it).")
            .arg(side_words(args.side("side")));
    }
    if (is(code::kFootNotInjuredSide)) {
        return tr("The foot on the platform (%1) is not the patient's recorded injured side (%2); confirmed "
                  "by the clinician.")
            .arg(side_words(args.side("side")), side_words(args.side("injured_side")));
    }
    if (is(code::kChecklist)) {
        return checklist_words(args);
    }
    if (is(code::kPainBeforeNotStored)) {
        return tr("The pain before the run could not be stored on its own: %1").arg(args.text("error"));
    }
    if (is(code::kPainPressed)) {
        return pain_pressed_words(args);
    }
    if (is(code::kPainRated)) {
        return tr("Pain rated %1/10.").arg(args.text("rating"));
    }
    if (is(code::kPainStopRuleReached)) {
        return tr("Pain %1/10 reaches the patient's stop rule (%2/10): the session is stopped.")
            .arg(args.text("rating"), args.text("stop_at"));
    }
    if (is(code::kProfileLoosened)) {
        return tr("Device profile changed from %1 to %2, confirmed although it allows more (%3 limits "
                  "looser; the Settings screen listed them).")
            .arg(args.text("from"), args.text("to"), args.text("looser"));
    }
    if (is(code::kJogStarted)) {
        return tr("Jog at %1°/s; %2 on the platform.")
            .arg(args.number("speed_deg_s"), 0, 'f', 1)
            .arg(side_words(args.side("side")));
    }
    if (is(code::kRangeMarked)) {
        return range_marked_words(args);
    }
    if (is(code::kNotStartedLogUnavailable)) {
        return tr("Not started: the run's log could not be opened (%1).").arg(args.text("error"));
    }
    return {};
}

}  // namespace

QString fault_words(const sessions::EventArgs& fault) {
    Args args(fault);
    const QString words = cause_words(args);
    return args.complete() ? words : QString();
}

QString event_words(const sessions::RunEvent& event, kinematics::FootSide side) {
    const QString message = QString::fromStdString(event.message);
    if (event.code.empty()) {
        return message;
    }
    Args args(event.args);
    const QString words = coded_words(QString::fromStdString(event.code), args, side);
    return words.isEmpty() || !args.complete() ? message : words;
}

}  // namespace talus::ui
