#include "common/run_wording.hpp"

#include <QCoreApplication>
#include <QDateTime>

#include "common/event_wording.hpp"
#include "common/exercise_wording.hpp"

namespace talus::ui {

namespace {
// lupdate files free-function tr() calls under the enclosing namespace, so that is the context the .ts
// files hold these messages in; looking them up anywhere else leaves them in English.
QString tr(const char* text) {
    return QCoreApplication::translate("talus::ui", text);
}

/// A fault's cause in the clinician's words; the device layer's own when this console cannot word it.
QString fault_text(const clinic::RunEnding& ending) {
    const QString words = fault_words(ending.fault);
    return words.isEmpty() ? QString::fromStdString(ending.reason) : words;
}
}  // namespace

QString outcome_label(const std::optional<sessions::RunOutcome>& outcome) {
    if (!outcome) {
        return tr("interrupted");
    }
    switch (*outcome) {
        case sessions::RunOutcome::kCompleted:
            return tr("completed");
        case sessions::RunOutcome::kStopped:
            return tr("stopped");
        case sessions::RunOutcome::kEmergencyStop:
            return tr("emergency stop");
        case sessions::RunOutcome::kDeviceFault:
            return tr("device fault");
    }
    return {};
}

QString in_progress_label() {
    return tr("in progress");
}

QString event_label(sessions::EventKind kind) {
    switch (kind) {
        case sessions::EventKind::kPause:
            return tr("paused");
        case sessions::EventKind::kResume:
            return tr("resumed");
        case sessions::EventKind::kStop:
            return tr("stopped");
        case sessions::EventKind::kEmergencyStop:
            return tr("emergency stop");
        case sessions::EventKind::kFault:
            return tr("fault");
        case sessions::EventKind::kNote:
            return tr("note");
        case sessions::EventKind::kSpeed:
            return tr("speed");
        case sessions::EventKind::kDevice:
            return tr("device");
        case sessions::EventKind::kPain:
            return tr("pain");
    }
    return {};
}

QString ending_what_happened(const clinic::RunEnding& ending) {
    if (ending.jog) {
        return jog_ending_what_happened(ending);
    }
    const QString at = clock_text(ending.progress.plan_time_s);
    switch (ending.outcome) {
        case sessions::RunOutcome::kCompleted:
            return tr("The session is complete.");
        case sessions::RunOutcome::kStopped:
            return tr("Stopped at %1 of the plan; the platform went back to neutral.").arg(at);
        case sessions::RunOutcome::kEmergencyStop:
            return tr("Emergency stop at %1 of the plan: the platform halted where it was.").arg(at);
        case sessions::RunOutcome::kDeviceFault:
            if (ending.halt_unconfirmed()) {
                return tr("%1 (at %2 of the plan). Press the platform's hardware emergency stop now, or "
                          "switch the platform off.")
                    .arg(fault_text(ending), at);
            }
            return tr("Device fault at %1 of the plan: %2. The platform was halted.")
                .arg(at, fault_text(ending));
    }
    return {};
}

QString jog_ending_what_happened(const clinic::RunEnding& ending) {
    switch (ending.outcome) {
        case sessions::RunOutcome::kCompleted:
            return tr("The jog ended; the platform holds where it was left.");
        case sessions::RunOutcome::kStopped:
            return tr("The jog did not start: %1.").arg(QString::fromStdString(ending.reason));
        case sessions::RunOutcome::kEmergencyStop:
            return tr("Emergency stop during the jog: the platform halted where it was.");
        case sessions::RunOutcome::kDeviceFault:
            if (ending.halt_unconfirmed()) {
                return tr("%1 (during the jog). Press the platform's hardware emergency stop now, or switch "
                          "the platform off.")
                    .arg(fault_text(ending));
            }
            return tr("Device fault during the jog: %1. The platform was halted.").arg(fault_text(ending));
    }
    return {};
}

QString ending_what_was_kept(const clinic::RunEnding& ending) {
    if (ending.log_problem) {
        return tr("The log of run %1 is incomplete: %2. What was written before is kept.")
            .arg(ending.run_id)
            .arg(QString::fromStdString(*ending.log_problem));
    }
    return tr("Kept: run %1 with %2 samples and every event, saved as \"%3\"; it can be replayed.")
        .arg(ending.run_id)
        .arg(ending.samples_kept)
        .arg(outcome_label(ending.outcome));
}

QString iso_to_local_text(const std::string& iso8601) {
    const QDateTime time = QDateTime::fromString(QString::fromStdString(iso8601), Qt::ISODate);
    return time.isValid() ? time.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm"))
                          : QString::fromStdString(iso8601);
}

}  // namespace talus::ui
